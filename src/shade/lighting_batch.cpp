// Batched lighting: light_point (lighting.cpp) over a structure-of-arrays batch of points.
//
// Why it exists: per-pixel Phong shading evaluates the lighting equation millions of times a
// frame, and light_point, one point and one light at a time with a libm powf per term, is
// the bottleneck. light_batch evaluates the same equation light by light over blocks of
// kBlock points, in short branch-free loops that the compiler vectorizes (SSE2 baseline, AVX2
// where the CPU has it). light_point stays the reference: the tests compare against it.
//
// Exactness: every float operation of light_point is reproduced in the same order (the same
// dot product association, the same guards, selects instead of branches), so the geometric
// terms, the cone test `c > cos_cutoff` and the lit test `n.L > 0` are bit-identical to the
// scalar code. The one difference is pow: libm's powf is not vectorizable, so x^e is
// evaluated here in double (pow_int for small whole exponents, pow_poly otherwise) and
// rounded once to float; both are accurate to far below a float ulp, so a result differs
// from powf's by at most one ulp and the lit colour by ~1e-7 relative.
//
// The AVX2 and baseline paths compile the same source; AVX2 does not include FMA, so there
// is no contraction and both paths give bit-identical results.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>

#include <immintrin.h>

#include "glint/shade/lighting.h"

// The loops below compute values on both sides of a select and pick one (as the vector code
// does); without this GCC keeps each FP operation under its condition (it could trap) and
// gives up if-converting, so nothing vectorizes. No FP results change.
#pragma GCC optimize("no-trapping-math")
// Library inline functions (std::bit_cast, std::sqrt) compiled without that pragma are not
// inlined into the functions below, so these use the builtins directly. sqrt in particular
// is a libm call that may set errno in this build (no -fno-math-errno), which the
// vectorizer cannot handle: square roots go through sqrt_block (SSE sqrtps, correctly
// rounded like sqrtf) between the loops.

#define GLINT_BATCH_INLINE [[gnu::always_inline]] inline

namespace glint::shade {
namespace {

// Points per block: the block's inputs and per-light scratch (~10 KiB) stay in L1.
constexpr size_t kBlock = 64;

// ---------------------------------------------------------------------------------------
// pow(x, e) for x >= 0, e > 0, vectorizable, computed in double:
//   x = m · 2^E with m in [√½, √2)                       (exact, from the float's bits)
//   ln m = 2·atanh(z) = 2·(z + z³/3 + z⁵/5 + …),  z = (m − 1)/(m + 1), |z| ≤ 3 − 2√2
//   y = e · (E + ln m / ln 2),  x^e = 2^y = 2^n · 2^f,  n = round(y), |f| ≤ ½
//   2^f = Σ (f ln 2)^k / k!,  2^n from the exponent bits
//
// Error bounds (relative, before the final rounding to float):
// - log: |z|² ≤ (3 − 2√2)² = 0.02944; the series cut after z^13/13 leaves
//   ≤ z^14/15 / (1 − z²) = 1.3e-12 of ln m. |E| ≥ 1 wherever E and ln m differ in sign and
//   |log2 m| ≤ ½, so the error in log2 x is ≤ 1.3e-12·|log2 x|, i.e. ≤ 1.3e-12·|y| in y:
//   ≤ 2e-10 for every |y| ≤ 150 (results down to 1e-45), i.e. ≤ 1.4e-10 relative in 2^y.
// - exp2: the Taylor series of e^t, |t| ≤ ½ ln 2 = 0.3466, cut after degree 9, leaves
//   ≤ t^10/10! · e^|t| = 9.7e-12.
// - double rounding of the few dozen operations: ~1e-14.
// Total ≲ 2e-10, far below the float half-ulp (≥ 3e-8): the float result is the correctly
// rounded x^e except within 2e-10 of a rounding boundary, and never more than one ulp off.
// Results below the float range flush to 0 (through the double → float conversion), results
// above it give inf, as powf.
constexpr int kLogTerms = 7;    // z, z³/3, …, z^13/13
constexpr int kExp2Degree = 9;  // 2^f to f^9
constexpr double kLn2 = 0.693147180559945309417232121458176568;
constexpr double kInvLn2 = 1.442695040888963407359924681001892137;
constexpr float kSqrtHalfSplit = 1.41421356f;  // m above this is halved: m in [0.7071, 1.4142]
constexpr float kTwoPow24 = 16777216.0f;       // lifts float subnormals into the normal range
constexpr uint32_t kFloatMantissaMask = 0x007fffffu;
constexpr uint32_t kFloatOneBits = 0x3f800000u;
constexpr int kFloatExponentBias = 127;
constexpr int kFloatMantissaBits = 23;
// |y| is clamped so that 2^n stays a normal double: 2^±160 is already far outside float.
constexpr double kMaxAbsExp2 = 160.0;
// Adding 1.5·2^52 rounds a double of magnitude < 2^51 to an integer (round to nearest) and
// leaves that integer in the low mantissa bits.
constexpr double kRoundMagic = 6755399441055744.0;
constexpr uint64_t kDoubleExponentBias = 1023;
constexpr int kDoubleMantissaBits = 52;

struct Exp2Poly {
  double c[kExp2Degree + 1];  // c[k] = (ln 2)^k / k!
};
constexpr Exp2Poly make_exp2_poly() {
  Exp2Poly p{};
  p.c[0] = 1.0;
  for (int k = 1; k <= kExp2Degree; ++k) p.c[k] = p.c[k - 1] * kLn2 / k;
  return p;
}
constexpr Exp2Poly kExp2Poly = make_exp2_poly();

// x^e for finite x >= 0 and e > 0 (0^e = 0). Branch-free, so loops over it vectorize.
GLINT_BATCH_INLINE float pow_positive(float x, double e) {
  // Split x = m · 2^ex exactly, in float: subnormals scaled up first.
  const bool subnormal = x < FLT_MIN;
  const float xs = subnormal ? x * kTwoPow24 : x;
  const uint32_t bits = __builtin_bit_cast(uint32_t, xs);
  const int32_t biased = int32_t(bits >> kFloatMantissaBits);
  const int32_t ex0 = biased - kFloatExponentBias - (subnormal ? 24 : 0);
  const float m1 =
      __builtin_bit_cast(float, (bits & kFloatMantissaMask) | kFloatOneBits);  // [1, 2)
  const bool high = m1 > kSqrtHalfSplit;
  const float mf = high ? m1 * 0.5f : m1;
  const int32_t ex = high ? ex0 + 1 : ex0;

  // ln m by the atanh series (Horner in z²).
  const double m = mf;
  const double z = (m - 1.0) / (m + 1.0);
  const double z2 = z * z;
  double s = 1.0 / (2 * kLogTerms - 1);
  for (int k = kLogTerms - 2; k >= 0; --k) s = s * z2 + 1.0 / (2 * k + 1);
  const double ln_m = 2.0 * z * s;
  double y = e * (double(ex) + ln_m * kInvLn2);
  y = y < -kMaxAbsExp2 ? -kMaxAbsExp2 : y;
  y = y > kMaxAbsExp2 ? kMaxAbsExp2 : y;

  // 2^y = 2^n · 2^f.
  const double shifted = y + kRoundMagic;
  const double n = shifted - kRoundMagic;
  const double f = y - n;
  double p = kExp2Poly.c[kExp2Degree];
  for (int k = kExp2Degree - 1; k >= 0; --k) p = p * f + kExp2Poly.c[k];
  // The low bits of `shifted` hold n (two's complement); + bias, shifted into the exponent.
  const uint64_t scale_bits = (__builtin_bit_cast(uint64_t, shifted) + kDoubleExponentBias)
                              << kDoubleMantissaBits;
  const float r = float(p * __builtin_bit_cast(double, scale_bits));
  return x > 0.0f ? r : 0.0f;
}

// How x^e is evaluated for one exponent (uniform over a call).
enum class PowKind {
  one,    // e = 0: x^0 = 1, as powf (0^0 = 1 included)
  whole,  // e in {1, 2, …, kPowIntMax}: repeated squaring
  poly,   // anything else: pow_positive
};

PowKind pow_kind(float e) {
  if (e == 0.0f) return PowKind::one;
  if (e >= 1.0f && e <= batch_detail::kPowIntMax && e == std::floor(e)) return PowKind::whole;
  return PowKind::poly;
}

// ---------------------------------------------------------------------------------------
// One block of points and the scratch of the light being added.
struct Block {
  alignas(64) float px[kBlock];
  alignas(64) float py[kBlock];
  alignas(64) float pz[kBlock];
  alignas(64) float nx[kBlock];
  alignas(64) float ny[kBlock];
  alignas(64) float nz[kBlock];
  alignas(64) float vx[kBlock];  // unit vector towards the eye (local viewer)
  alignas(64) float vy[kBlock];
  alignas(64) float vz[kBlock];
  alignas(64) float r[kBlock];  // the colour so far
  alignas(64) float g[kBlock];
  alignas(64) float b[kBlock];
  // Per light.
  alignas(64) float lx[kBlock];  // unit vector towards the light (0 at d = 0)
  alignas(64) float ly[kBlock];
  alignas(64) float lz[kBlock];
  alignas(64) float k[kBlock];         // attenuation · spot
  alignas(64) float cos_axis[kBlock];  // spot: -L · spot axis
  alignas(64) float ndl[kBlock];       // n · L
  alignas(64) float base[kBlock];      // the argument of the pow being evaluated
  alignas(64) float sf[3][kBlock];     // pow results: spot factor, specular per channel
  alignas(64) float square[kBlock];    // sqrt_block's argument
  alignas(64) float root[kBlock];      // and result
  alignas(64) double acc[kBlock];      // pow_whole scratch
  alignas(64) double sq[kBlock];
};

// root = sqrt(square), correctly rounded (IEEE), as std::sqrt.
GLINT_BATCH_INLINE void sqrt_block(Block& b) {
  static_assert(kBlock % 4 == 0);
  for (size_t i = 0; i < kBlock; i += 4)
    _mm_store_ps(b.root + i, _mm_sqrt_ps(_mm_load_ps(b.square + i)));
}

// out[i] = base[i]^e for the whole block.
GLINT_BATCH_INLINE void pow_block(Block& b, float e, PowKind kind, float* out) {
  switch (kind) {
    case PowKind::one:
      for (size_t i = 0; i < kBlock; ++i) out[i] = 1.0f;
      return;
    case PowKind::whole: {
      // Binary powering; each squaring at most doubles the relative error, so for e <= 128
      // the double result is within ~3e-14 of x^e before the rounding to float.
      unsigned bitsleft = unsigned(e);
      for (size_t i = 0; i < kBlock; ++i) {
        b.sq[i] = b.base[i];
        b.acc[i] = 1.0;
      }
      for (;;) {
        if (bitsleft & 1u)
          for (size_t i = 0; i < kBlock; ++i) b.acc[i] *= b.sq[i];
        bitsleft >>= 1;
        if (bitsleft == 0) break;
        for (size_t i = 0; i < kBlock; ++i) b.sq[i] *= b.sq[i];
      }
      for (size_t i = 0; i < kBlock; ++i) out[i] = float(b.acc[i]);
      return;
    }
    case PowKind::poly: {
      const double ed = e;
      for (size_t i = 0; i < kBlock; ++i) out[i] = pow_positive(b.base[i], ed);
      return;
    }
  }
}

// max(x, 0) that also maps NaN to 0, as lighting.cpp's positive().
GLINT_BATCH_INLINE float positive(float x) {
  return x > 0.0f ? x : 0.0f;
}

// v per point: -normalize(p), or +z at p = 0 (lighting.cpp's view_vector).
GLINT_BATCH_INLINE void view_vectors(Block& b) {
  for (size_t i = 0; i < kBlock; ++i)
    b.square[i] = (b.px[i] * b.px[i] + b.py[i] * b.py[i]) + b.pz[i] * b.pz[i];
  sqrt_block(b);
  for (size_t i = 0; i < kBlock; ++i) {
    const float len2 = b.square[i];
    const float inv = 1.0f / b.root[i];
    const bool ok = len2 > 0.0f;
    b.vx[i] = ok ? -b.px[i] * inv : 0.0f;
    b.vy[i] = ok ? -b.py[i] * inv : 0.0f;
    b.vz[i] = ok ? -b.pz[i] * inv : 1.0f;
  }
}

// L, attenuation, the spot's cosine and n.L (lighting.cpp's sample_light and the n.L dot).
template <bool kPositional, bool kAttenuated, bool kSpot>
GLINT_BATCH_INLINE void sample_light(Block& b, const EyeLight& l) {
  const vec3 pos = l.position, to = l.to_light, axis = l.spot_direction;
  const float kc = l.kc, kl = l.kl, kq = l.kq;
  if constexpr (kPositional) {
    for (size_t i = 0; i < kBlock; ++i) {
      const float dx = pos.x - b.px[i], dy = pos.y - b.py[i], dz = pos.z - b.pz[i];
      b.square[i] = (dx * dx + dy * dy) + dz * dz;
    }
    sqrt_block(b);
  }
  for (size_t i = 0; i < kBlock; ++i) {
    float lx = to.x, ly = to.y, lz = to.z, att = 1.0f;
    if constexpr (kPositional) {
      const float dx = pos.x - b.px[i], dy = pos.y - b.py[i], dz = pos.z - b.pz[i];
      const float dd = b.square[i];
      const float inv_raw = 1.0f / b.root[i];
      const float inv = dd > 0.0f ? inv_raw : 0.0f;  // d = 0: L = 0, not NaN
      lx = dx * inv;
      ly = dy * inv;
      lz = dz * inv;
      if constexpr (kAttenuated) {
        const float dist = dd * inv;
        const float den = (kc + kl * dist) + kq * dd;
        att = 1.0f / (den < FLT_MIN ? FLT_MIN : den);  // std::max(den, FLT_MIN)
      }
    }
    b.lx[i] = lx;
    b.ly[i] = ly;
    b.lz[i] = lz;
    b.k[i] = att;
    if constexpr (kSpot) b.cos_axis[i] = -((lx * axis.x + ly * axis.y) + lz * axis.z);
    b.ndl[i] = (b.nx[i] * lx + b.ny[i] * ly) + b.nz[i] * lz;
  }
}

GLINT_BATCH_INLINE void sample_light(Block& b, const EyeLight& l) {
  if (!l.positional) {
    if (l.spot)
      sample_light<false, false, true>(b, l);
    else
      sample_light<false, false, false>(b, l);
  } else if (l.attenuated) {
    if (l.spot)
      sample_light<true, true, true>(b, l);
    else
      sample_light<true, true, false>(b, l);
  } else {
    if (l.spot)
      sample_light<true, false, true>(b, l);
    else
      sample_light<true, false, false>(b, l);
  }
}

// k *= the range window of a ranged positional light, right after sample_light (whose
// square and root still hold d² and d): lighting.cpp's range_window, operation for operation.
// Called only for lights with a range, so lights without one cost nothing more.
GLINT_BATCH_INLINE void apply_range(Block& b, const EyeLight& l) {
  const float range = l.range;
  for (size_t i = 0; i < kBlock; ++i) {
    const float dd = b.square[i];
    const float inv_raw = 1.0f / b.root[i];
    const float inv = dd > 0.0f ? inv_raw : 0.0f;
    const float q = (dd * inv) / range;
    const float q2 = q * q;
    const float t = 1.0f - q2 * q2;
    const float c = t > 0.0f ? t : 0.0f;
    b.k[i] = b.k[i] * (c * c);
  }
}

// k *= spot, spot = c > cos_cutoff ? c^exponent : 0 (strict, as Mesa).
GLINT_BATCH_INLINE void apply_spot(Block& b, const EyeLight& l) {
  const float cos_cutoff = l.cos_cutoff;
  for (size_t i = 0; i < kBlock; ++i) {
    const float c = b.cos_axis[i];
    b.base[i] = c > cos_cutoff ? c : 1.0f;  // keeps the pow's argument in range outside
  }
  pow_block(b, l.spot_exponent, pow_kind(l.spot_exponent), b.sf[0]);
  for (size_t i = 0; i < kBlock; ++i) {
    const float spot = b.cos_axis[i] > cos_cutoff ? b.sf[0][i] : 0.0f;
    b.k[i] = b.k[i] * spot;
  }
}

GLINT_BATCH_INLINE bool any_nonzero(const float* k) {
  unsigned any = 0;
  for (size_t i = 0; i < kBlock; ++i) any |= k[i] != 0.0f ? 1u : 0u;
  return any != 0;
}

GLINT_BATCH_INLINE bool any_lit(const Block& b) {
  unsigned any = 0;
  for (size_t i = 0; i < kBlock; ++i) any |= (b.ndl[i] > 0.0f && b.k[i] != 0.0f) ? 1u : 0u;
  return any != 0;
}

enum class HalfVector { constant, computed, reflection };

// base = the specular term's argument: max(n.h, 0) (blinn) or max(r.v, 0) (reflection).
template <HalfVector kHalf, bool kLocal>
GLINT_BATCH_INLINE void specular_base(Block& b, vec3 h_const) {
  if constexpr (kHalf == HalfVector::computed) {
    for (size_t i = 0; i < kBlock; ++i) {
      const float vx = kLocal ? b.vx[i] : 0.0f;
      const float vy = kLocal ? b.vy[i] : 0.0f;
      const float vz = kLocal ? b.vz[i] : 1.0f;
      const float sx = b.lx[i] + vx, sy = b.ly[i] + vy, sz = b.lz[i] + vz;
      b.square[i] = (sx * sx + sy * sy) + sz * sz;
    }
    sqrt_block(b);
  }
  for (size_t i = 0; i < kBlock; ++i) {
    const float nx = b.nx[i], ny = b.ny[i], nz = b.nz[i];
    // The same arithmetic as lighting.cpp with v = (0, 0, 1) for the infinite viewer.
    const float vx = kLocal ? b.vx[i] : 0.0f;
    const float vy = kLocal ? b.vy[i] : 0.0f;
    const float vz = kLocal ? b.vz[i] : 1.0f;
    float x;
    if constexpr (kHalf == HalfVector::constant) {
      x = (nx * h_const.x + ny * h_const.y) + nz * h_const.z;
    } else if constexpr (kHalf == HalfVector::computed) {
      const float sx = b.lx[i] + vx, sy = b.ly[i] + vy, sz = b.lz[i] + vz;
      const float len2 = b.square[i];
      const float inv_raw = 1.0f / b.root[i];
      const float inv = len2 > 0.0f ? inv_raw : 0.0f;  // L = -v: no highlight
      x = (nx * (sx * inv) + ny * (sy * inv)) + nz * (sz * inv);
    } else {
      const float t = 2.0f * b.ndl[i];
      const float rx = t * nx - b.lx[i], ry = t * ny - b.ly[i], rz = t * nz - b.lz[i];
      x = (rx * vx + ry * vy) + rz * vz;
    }
    b.base[i] = positive(x);
  }
}

template <HalfVector kHalf>
GLINT_BATCH_INLINE void specular_base(Block& b, vec3 h_const, bool local) {
  if (local)
    specular_base<kHalf, true>(b, h_const);
  else
    specular_base<kHalf, false>(b, h_const);
}

// Per-call constants of the material (lighting.cpp's MaterialFlags and pow choices).
struct MaterialInfo {
  bool specular;         // s_cm != 0
  bool shininess_equal;  // one pow serves all three channels
  PowKind kind[3];
};

MaterialInfo material_info(const Material& m) {
  MaterialInfo mi;
  mi.specular = m.specular != vec3(0.0f);
  mi.shininess_equal = m.shininess.x == m.shininess.y && m.shininess.y == m.shininess.z;
  for (int c = 0; c < 3; ++c) mi.kind[c] = pow_kind(m.shininess[c]);
  return mi;
}

// c += k·(a + [n.L > 0]·(n.L·d + [specular]·sf·s)) where k != 0, per channel, in
// lighting.cpp's order of operations.
// The specular factors are b.sf[0] for all channels (kEqualShininess) or b.sf[0..2].
template <bool kSpecular, bool kEqualShininess>
GLINT_BATCH_INLINE void accumulate(Block& b, vec3 a, vec3 d, vec3 s) {
  constexpr int kG = kEqualShininess ? 0 : 1, kB = kEqualShininess ? 0 : 2;
  for (size_t i = 0; i < kBlock; ++i) {
    const float ndl = b.ndl[i], k = b.k[i];
    const bool lit = ndl > 0.0f;
    float cr = a.x, cg = a.y, cb = a.z;
    const float dr = cr + ndl * d.x, dg = cg + ndl * d.y, db = cb + ndl * d.z;
    cr = lit ? dr : cr;
    cg = lit ? dg : cg;
    cb = lit ? db : cb;
    if constexpr (kSpecular) {
      const float sr = cr + b.sf[0][i] * s.x;
      const float sg = cg + b.sf[kG][i] * s.y;
      const float sb = cb + b.sf[kB][i] * s.z;
      cr = lit ? sr : cr;
      cg = lit ? sg : cg;
      cb = lit ? sb : cb;
    }
    // k = 0 (outside the cone) adds nothing, not even 0·inf. (Selecting the addend rather
    // than the sum keeps the store unconditional, which the vectorizer needs.)
    const bool on = k != 0.0f;
    const float ar = k * cr, ag = k * cg, ab = k * cb;
    b.r[i] += on ? ar : 0.0f;
    b.g[i] += on ? ag : 0.0f;
    b.b[i] += on ? ab : 0.0f;
  }
}

// Adds one light to the block's colour.
GLINT_BATCH_INLINE void add_light(Block& b, const EyeLight& l, const Material& m,
                                  const MaterialInfo& mi, bool local, SpecularModel model) {
  sample_light(b, l);
  if (l.ranged) apply_range(b, l);
  if (l.spot) apply_spot(b, l);
  if (!any_nonzero(b.k)) return;  // the whole block outside the cone or the range
  const vec3 a = m.ambient * l.ambient, d = m.diffuse * l.diffuse;
  if (!(mi.specular && l.has_specular) || !any_lit(b)) {
    accumulate<false, true>(b, a, d, vec3(0.0f));
    return;
  }
  const vec3 s = m.specular * l.specular;
  const bool all_one =
      mi.kind[0] == PowKind::one && mi.kind[1] == PowKind::one && mi.kind[2] == PowKind::one;
  if (!all_one) {  // x^0 = 1 needs neither h nor r
    if (model == SpecularModel::reflection)
      specular_base<HalfVector::reflection>(b, vec3(0.0f), local);
    else if (!l.positional && !local)
      specular_base<HalfVector::constant>(b, l.half_vector, local);
    else
      specular_base<HalfVector::computed>(b, vec3(0.0f), local);
  }
  if (mi.shininess_equal) {
    pow_block(b, m.shininess.x, mi.kind[0], b.sf[0]);
    accumulate<true, true>(b, a, d, s);
  } else {
    for (int c = 0; c < 3; ++c) pow_block(b, m.shininess[c], mi.kind[c], b.sf[c]);
    accumulate<true, false>(b, a, d, s);
  }
}

GLINT_BATCH_INLINE void load_block(Block& b, const PointBatch& pts, size_t start, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    b.px[i] = pts.px[start + i];
    b.py[i] = pts.py[start + i];
    b.pz[i] = pts.pz[start + i];
    b.nx[i] = pts.nx[start + i];
    b.ny[i] = pts.ny[start + i];
    b.nz[i] = pts.nz[start + i];
  }
  // The tail of the last block: harmless points (n = 0: unlit), results dropped.
  for (size_t i = n; i < kBlock; ++i) b.px[i] = b.py[i] = b.pz[i] = b.nx[i] = b.ny[i] = b.nz[i] = 0;
}

GLINT_BATCH_INLINE void light_batch_impl(const LightingInputs& in, const Material& m,
                                         const PointBatch& pts, SpecularModel model, float* out_r,
                                         float* out_g, float* out_b) {
  const MaterialInfo mi = material_info(m);
  const vec3 base = m.emission + m.ambient * in.scene_ambient;
  Block b;
  for (size_t start = 0; start < pts.count; start += kBlock) {
    const size_t n = std::min(kBlock, pts.count - start);
    load_block(b, pts, start, n);
    for (size_t i = 0; i < kBlock; ++i) {
      b.r[i] = base.x;
      b.g[i] = base.y;
      b.b[i] = base.z;
    }
    if (in.local_viewer) view_vectors(b);
    for (const EyeLight& l : in.lights) add_light(b, l, m, mi, in.local_viewer, model);
    for (size_t i = 0; i < n; ++i) {
      out_r[start + i] = b.r[i];
      out_g[start + i] = b.g[i];
      out_b[start + i] = b.b[i];
    }
  }
}

// light_batch_impl's block loop with add_light's factor steps, but handing each light's
// factors to the hook instead of accumulating (add_light's order of operations, so the
// factors are the ones light_batch sums).
GLINT_BATCH_INLINE void light_factors_impl(const LightingInputs& in, const Material& m,
                                           const PointBatch& pts, SpecularModel model,
                                           LightHook& hook) {
  const MaterialInfo mi = material_info(m);
  const bool local = in.local_viewer;
  Block b;
  for (size_t start = 0; start < pts.count; start += kBlock) {
    const size_t n = std::min(kBlock, pts.count - start);
    load_block(b, pts, start, n);
    if (local) view_vectors(b);
    for (size_t li = 0; li < in.lights.size(); ++li) {
      const EyeLight& l = in.lights[li];
      sample_light(b, l);
      if (l.ranged) apply_range(b, l);
      if (l.spot) apply_spot(b, l);
      LightFactors f;
      f.first = start;
      f.count = n;
      f.n_dot_l = b.ndl;
      f.k = b.k;
      if (mi.specular && l.has_specular) {
        const bool all_one =
            mi.kind[0] == PowKind::one && mi.kind[1] == PowKind::one && mi.kind[2] == PowKind::one;
        if (!all_one) {
          if (model == SpecularModel::reflection)
            specular_base<HalfVector::reflection>(b, vec3(0.0f), local);
          else if (!l.positional && !local)
            specular_base<HalfVector::constant>(b, l.half_vector, local);
          else
            specular_base<HalfVector::computed>(b, vec3(0.0f), local);
        }
        if (mi.shininess_equal) {
          pow_block(b, m.shininess.x, mi.kind[0], b.sf[0]);
          f.specular[0] = f.specular[1] = f.specular[2] = b.sf[0];
        } else {
          for (int c = 0; c < 3; ++c) pow_block(b, m.shininess[c], mi.kind[c], b.sf[c]);
          f.specular[0] = b.sf[0];
          f.specular[1] = b.sf[1];
          f.specular[2] = b.sf[2];
        }
      }
      hook.add_light(li, l, f);
    }
  }
}

void light_factors_baseline(const LightingInputs& in, const Material& m, const PointBatch& pts,
                            SpecularModel model, LightHook& hook) {
  light_factors_impl(in, m, pts, model, hook);
}

[[gnu::target("avx2")]] void light_factors_avx2(const LightingInputs& in, const Material& m,
                                                const PointBatch& pts, SpecularModel model,
                                                LightHook& hook) {
  light_factors_impl(in, m, pts, model, hook);
}

void light_batch_baseline(const LightingInputs& in, const Material& m, const PointBatch& pts,
                          SpecularModel model, float* out_r, float* out_g, float* out_b) {
  light_batch_impl(in, m, pts, model, out_r, out_g, out_b);
}

[[gnu::target("avx2")]] void light_batch_avx2(const LightingInputs& in, const Material& m,
                                              const PointBatch& pts, SpecularModel model,
                                              float* out_r, float* out_g, float* out_b) {
  light_batch_impl(in, m, pts, model, out_r, out_g, out_b);
}

bool detect_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}

// Blocks of pow for the pow_* entry points.
template <PowKind kKind>
void pow_span(const float* x, float e, float* out, size_t count) {
  Block b;
  for (size_t start = 0; start < count; start += kBlock) {
    const size_t n = std::min(kBlock, count - start);
    for (size_t i = 0; i < n; ++i) b.base[i] = x[start + i];
    for (size_t i = n; i < kBlock; ++i) b.base[i] = 1.0f;
    pow_block(b, e, kKind, b.sf[0]);
    for (size_t i = 0; i < n; ++i) out[start + i] = b.sf[0][i];
  }
}

}  // namespace

void light_batch(const LightingInputs& in, const Material& m, const PointBatch& pts,
                 SpecularModel model, float* out_r, float* out_g, float* out_b) {
  static const bool avx2 = detect_avx2();
  if (avx2)
    light_batch_avx2(in, m, pts, model, out_r, out_g, out_b);
  else
    light_batch_baseline(in, m, pts, model, out_r, out_g, out_b);
}

void light_batch_factors(const LightingInputs& in, const Material& m, const PointBatch& pts,
                         SpecularModel model, LightHook& hook) {
  if (batch_detail::cpu_has_avx2())
    light_factors_avx2(in, m, pts, model, hook);
  else
    light_factors_baseline(in, m, pts, model, hook);
}

namespace batch_detail {

void pow_poly(const float* x, float e, float* out, size_t count) {
  if (e == 0.0f)
    pow_span<PowKind::one>(x, e, out, count);
  else
    pow_span<PowKind::poly>(x, e, out, count);
}

void pow_int(const float* x, float e, float* out, size_t count) {
  pow_span<PowKind::whole>(x, e, out, count);
}

void light_batch_path(bool avx2, const LightingInputs& in, const Material& m, const PointBatch& pts,
                      SpecularModel model, float* out_r, float* out_g, float* out_b) {
  if (avx2 && cpu_has_avx2())
    light_batch_avx2(in, m, pts, model, out_r, out_g, out_b);
  else
    light_batch_baseline(in, m, pts, model, out_r, out_g, out_b);
}

bool cpu_has_avx2() {
  static const bool avx2 = detect_avx2();
  return avx2;
}

}  // namespace batch_detail
}  // namespace glint::shade
