// The one file that talks to OpenColorIO: OCIO exceptions become diagnostics (or, for the
// throwing entry points, glint::Error) here.
#include "glint/color/color_pipeline.h"

#include <OpenColorIO/OpenColorIO.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <system_error>
#include <utility>

#include "glint/core/diagnostic.h"
#include "glint/core/error.h"

namespace OCIO = OCIO_NAMESPACE;
namespace fs = std::filesystem;

namespace glint::color {

namespace {

constexpr const char* kEmbeddedName = "embedded glint config";
// The names glint's linear Rec.709 source is looked up by, canonical name first.
constexpr const char* kLinearRec709 = "Linear Rec.709 (sRGB)";
constexpr const char* kLinearRec709Alias = "lin_rec709";
// Pixels handed to OCIO per call in apply(FloatImage&): bounds the gather buffer.
constexpr size_t kApplyChunkPixels = 4096;
// Largest config file read: the ASWF studio config is about 200 KB; LUTs are separate files.
constexpr uint64_t kMaxConfigBytes = uint64_t(16) << 20;

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A name the config does not have, reported where it was written:
//   message `unknown display "x" in <config>`, hint `did you mean "y"? valid displays: "a", "b"`
// what() joins message and hint with "; " for the throwing entry points.
struct NameError : Error {
  NameError(std::string message_text, std::string hint_text, FileLoc where)
      : Error(hint_text.empty() ? message_text : message_text + "; " + hint_text),
        message(std::move(message_text)),
        hint(std::move(hint_text)),
        loc(where) {}
  std::string message;
  std::string hint;
  FileLoc loc;
};

[[noreturn]] void throw_unknown(const std::string& what, const std::string& name,
                                const std::vector<std::string>& choices, const std::string& config,
                                FileLoc loc = kNoLoc) {
  const std::string msg = "unknown " + what + " \"" + name + "\" in " + config;
  const std::string key = lower(name);
  const std::string* best = nullptr;
  size_t best_distance = 0;
  for (const std::string& c : choices) {
    const size_t d = edit_distance(key, lower(c));
    if (!best || d < best_distance) {
      best = &c;
      best_distance = d;
    }
  }
  // A suggestion further away than half the name is noise, unless the name is part of it
  // ("aces" for "ACES 1.0 - SDR Video").
  if (!best || best_distance > std::max<size_t>(2, key.size() / 2)) {
    best = nullptr;
    for (const std::string& c : choices) {
      if (key.size() >= 3 && lower(c).find(key) != std::string::npos) {
        best = &c;
        break;
      }
    }
  }
  std::string hint = best ? "did you mean \"" + *best + "\"? " : std::string();
  hint += "valid " + what + "s:";
  for (size_t i = 0; i < choices.size(); ++i) {
    hint += (i ? ", \"" : " \"") + choices[i] + "\"";
  }
  throw NameError(msg, hint, loc);
}

// Exact match first, then case-insensitive (OCIO's own colour-space lookup is too).
const std::string* find_name(const std::vector<std::string>& names, const std::string& name) {
  for (const std::string& n : names) {
    if (n == name) return &n;
  }
  for (const std::string& n : names) {
    if (lower(n) == lower(name)) return &n;
  }
  return nullptr;
}

OCIO::BuiltinTransformRcPtr builtin(const char* style,
                                    OCIO::TransformDirection dir = OCIO::TRANSFORM_DIR_FORWARD) {
  auto t = OCIO::BuiltinTransform::Create();
  t->setStyle(style);
  t->setDirection(dir);
  return t;
}

OCIO::GroupTransformRcPtr group(std::initializer_list<OCIO::ConstTransformRcPtr> transforms) {
  auto g = OCIO::GroupTransform::Create();
  for (const auto& t : transforms) g->appendTransform(t->createEditableCopy());
  return g;
}

// True when `cpu` is a linear map (a matrix), tested on a grey and a colour at two
// exposures: OCIO 2.1 has no Config::isColorSpaceLinear.
bool is_linear(const OCIO::CPUProcessor& cpu) {
  float px[4][3] = {
      {0.18f, 0.18f, 0.18f}, {0.72f, 0.72f, 0.72f}, {0.5f, 0.2f, 0.1f}, {2.0f, 0.8f, 0.4f}};
  for (auto& p : px) cpu.applyRGB(p);
  for (int k = 0; k < 3; ++k) {
    if (std::abs(px[1][k] - 4.0f * px[0][k]) > 1e-4f * (1.0f + std::abs(px[1][k]))) return false;
    if (std::abs(px[3][k] - 4.0f * px[2][k]) > 1e-4f * (1.0f + std::abs(px[3][k]))) return false;
  }
  return true;
}

OCIO::ColorSpaceRcPtr colorspace(OCIO::ReferenceSpaceType ref, const char* name, const char* family,
                                 const char* description) {
  auto cs = OCIO::ColorSpace::Create(ref);
  cs->setName(name);
  cs->setFamily(family);
  cs->setDescription(description);
  return cs;
}

// The embedded config. The scene reference is linear Rec.709 (glint's working space), the
// display reference CIE-XYZ-D65. The transforms are the builtins the ASWF CG config 1.0.0
// uses, so `Standard` equals its `Un-tone-mapped` and the ACES view equals its ACES view.
OCIO::ConstConfigRcPtr build_embedded_config() {
  auto cfg = OCIO::Config::Create();
  cfg->setVersion(2, 1);
  cfg->setDescription("glint's embedded config: scene reference is linear Rec.709.");

  const auto scene = OCIO::REFERENCE_SPACE_SCENE;
  const auto display = OCIO::REFERENCE_SPACE_DISPLAY;
  const auto inverse = OCIO::TRANSFORM_DIR_INVERSE;
  const char* ap1_to_709 = "UTILITY - ACES-AP1_to_LINEAR-REC709_BFD";

  auto lin709 = colorspace(scene, kLinearRec709, "Utility",
                           "Linear Rec.709 primaries, D65 white; glint's rendering space.");
  lin709->addAlias(kLinearRec709Alias);
  cfg->addColorSpace(lin709);

  auto acescg = colorspace(scene, "ACEScg", "ACES", "ACES AP1 primaries, linear.");
  acescg->setTransform(builtin(ap1_to_709), OCIO::COLORSPACE_DIR_TO_REFERENCE);
  cfg->addColorSpace(acescg);

  auto aces = colorspace(scene, "ACES2065-1", "ACES", "ACES AP0 primaries, linear.");
  aces->setTransform(group({builtin("ACEScg_to_ACES2065-1", inverse), builtin(ap1_to_709)}),
                     OCIO::COLORSPACE_DIR_TO_REFERENCE);
  cfg->addColorSpace(aces);

  // Piecewise sRGB curve; forward decodes (encoded -> linear).
  auto srgb_curve = OCIO::ExponentWithLinearTransform::Create();
  const double gamma[4] = {2.4, 2.4, 2.4, 1.0};
  const double offset[4] = {0.055, 0.055, 0.055, 0.0};
  srgb_curve->setGamma(gamma);
  srgb_curve->setOffset(offset);
  auto srgb_tx = colorspace(scene, "sRGB - Texture", "Utility",
                            "Rec.709 primaries with the piecewise sRGB curve.");
  srgb_tx->addAlias("srgb_tx");
  srgb_tx->setTransform(srgb_curve, OCIO::COLORSPACE_DIR_TO_REFERENCE);
  cfg->addColorSpace(srgb_tx);

  auto raw = colorspace(scene, "raw", "Utility", "Data: conversions are no-ops.");
  raw->setIsData(true);
  cfg->addColorSpace(raw);

  cfg->addColorSpace(colorspace(display, "CIE-XYZ-D65", "Display", "The display reference."));
  auto srgb_display = colorspace(display, "sRGB - Display", "Display",
                                 "sRGB display: Rec.709 primaries, piecewise sRGB curve.");
  srgb_display->setTransform(builtin("DISPLAY - CIE-XYZ-D65_to_sRGB"),
                             OCIO::COLORSPACE_DIR_FROM_REFERENCE);
  cfg->addColorSpace(srgb_display);

  // The first view transform is the default one, used for colour space conversions across
  // references: no tone map.
  auto standard = OCIO::ViewTransform::Create(scene);
  standard->setName("Standard");
  standard->setDescription("Linear Rec.709 to CIE-XYZ-D65, no tone map.");
  standard->setTransform(
      group({builtin(ap1_to_709, inverse), builtin("UTILITY - ACES-AP1_to_CIE-XYZ-D65_BFD")}),
      OCIO::VIEWTRANSFORM_DIR_FROM_REFERENCE);
  cfg->addViewTransform(standard);

  auto aces_sdr = OCIO::ViewTransform::Create(scene);
  aces_sdr->setName("ACES 1.0 - SDR Video");
  aces_sdr->setDescription("ACES 1.0 Output Transform, SDR video.");
  aces_sdr->setTransform(
      group({builtin(ap1_to_709, inverse), builtin("ACEScg_to_ACES2065-1"),
             builtin("ACES-OUTPUT - ACES2065-1_to_CIE-XYZ-D65 - SDR-VIDEO_1.0")}),
      OCIO::VIEWTRANSFORM_DIR_FROM_REFERENCE);
  cfg->addViewTransform(aces_sdr);
  cfg->setDefaultViewTransformName("Standard");

  cfg->addDisplayView("sRGB", "Standard", "Standard", "sRGB - Display", "", "", "");
  cfg->addDisplayView("sRGB", "ACES 1.0 - SDR Video", "ACES 1.0 - SDR Video", "sRGB - Display", "",
                      "", "");
  cfg->addDisplayView("sRGB", "Raw", "raw", "");

  cfg->setRole(OCIO::ROLE_SCENE_LINEAR, kLinearRec709);
  cfg->setRole(OCIO::ROLE_RENDERING, kLinearRec709);
  cfg->setRole(OCIO::ROLE_DEFAULT, kLinearRec709);
  cfg->setRole(OCIO::ROLE_DATA, "raw");
  cfg->setRole(OCIO::ROLE_COLOR_PICKING, "sRGB - Texture");
  cfg->setRole(OCIO::ROLE_INTERCHANGE_SCENE, "ACES2065-1");
  cfg->setRole(OCIO::ROLE_INTERCHANGE_DISPLAY, "CIE-XYZ-D65");

  cfg->validate();
  return cfg;
}

// Reads the config file at `path` into `text`; returns why it could not, or empty. Opened
// without blocking (a FIFO does not wait for a writer) and checked on the opened descriptor,
// so the file checked is the file read: a FIFO, a device or a folder is refused, never read.
std::string read_config_text(const std::string& path, std::string& text) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return errno == ENOENT ? "no such file" : std::generic_category().message(errno);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return std::generic_category().message(errno);
  if (!S_ISREG(st.st_mode)) {
    return S_ISDIR(st.st_mode) ? "not a regular file (a directory)" : "not a regular file";
  }
  if (uint64_t(st.st_size) > kMaxConfigBytes) {
    return std::to_string(st.st_size) + " bytes, more than an OCIO config may have (" +
           std::to_string(kMaxConfigBytes) + ")";
  }
  text.clear();
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return std::generic_category().message(errno);
    if (n == 0) return {};
    if (text.size() + size_t(n) > kMaxConfigBytes) {
      return "more than " + std::to_string(kMaxConfigBytes) + " bytes (it grew while read)";
    }
    text.append(buffer, size_t(n));
  }
}

}  // namespace

struct ColorPipeline::Impl {
  OCIO::ConstConfigRcPtr config;
};

struct ColorPipeline::Processor::Impl {
  OCIO::ConstCPUProcessorRcPtr cpu;
};

ColorPipeline ColorPipeline::embedded() {
  ColorPipeline p;
  try {
    p.m_impl = std::make_shared<const Impl>(Impl{build_embedded_config()});
  } catch (const OCIO::Exception& e) {
    throw Error(std::string("cannot build the ") + kEmbeddedName + ": " + e.what());
  }
  p.m_origin = ConfigOrigin::embedded;
  p.m_linear_source = kLinearRec709;
  return p;
}

ColorPipeline ColorPipeline::open(const std::string& config_path, const std::string& env_ocio) {
  if (config_path.empty() && env_ocio.empty()) return embedded();
  ColorPipeline p;
  p.m_origin = config_path.empty() ? ConfigOrigin::env_ocio : ConfigOrigin::explicit_path;
  p.m_path = config_path.empty() ? env_ocio : config_path;
  const std::string where =
      "OCIO config \"" + p.m_path + "\"" + (config_path.empty() ? " (from $OCIO)" : "");

  std::string text;
  if (std::string why = read_config_text(p.m_path, text); !why.empty()) {
    throw Error("cannot load " + where + ": " + why);
  }
  try {
    std::istringstream stream(text);
    auto cfg = OCIO::Config::CreateFromStream(stream)->createEditableCopy();
    // What CreateFromFile would set: search paths and LUTs resolve from the config's folder.
    const fs::path folder = fs::absolute(fs::path(p.m_path)).parent_path();
    cfg->setWorkingDir(folder.c_str());
    cfg->validate();
    p.m_impl = std::make_shared<const Impl>(Impl{cfg});
  } catch (const OCIO::Exception& e) {
    throw Error("cannot load " + where + ": " + e.what());
  }

  const auto& cfg = p.m_impl->config;
  for (const char* name : {kLinearRec709, kLinearRec709Alias}) {
    if (auto cs = cfg->getColorSpace(name)) {
      p.m_linear_source = cs->getName();
      return p;
    }
  }
  auto cs = cfg->getColorSpace(OCIO::ROLE_SCENE_LINEAR);
  if (!cs) {
    throw Error("cannot use " + where + ": it has neither a \"" + kLinearRec709 +
                "\" colour space (alias \"" + kLinearRec709Alias +
                "\") nor a scene_linear role, so glint's linear Rec.709 source is unknown");
  }
  p.m_linear_source = cs->getName();
  p.m_source_from_role = true;
  return p;
}

std::string ColorPipeline::describe() const {
  return m_origin == ConfigOrigin::embedded ? kEmbeddedName : m_path;
}

std::vector<std::string> ColorPipeline::displays() const {
  const auto& cfg = m_impl->config;
  std::vector<std::string> out;
  for (int i = 0; i < cfg->getNumDisplays(); ++i) out.emplace_back(cfg->getDisplay(i));
  return out;
}

std::vector<std::string> ColorPipeline::views(const std::string& display) const {
  const std::vector<std::string> all = displays();
  const std::string* d = find_name(all, display);
  if (!d) throw_unknown("display", display, all, describe());
  const auto& cfg = m_impl->config;
  std::vector<std::string> out;
  for (int i = 0; i < cfg->getNumViews(d->c_str()); ++i) {
    out.emplace_back(cfg->getView(d->c_str(), i));
  }
  return out;
}

std::vector<std::string> ColorPipeline::colorspaces() const {
  const auto& cfg = m_impl->config;
  std::vector<std::string> out;
  const int n = cfg->getNumColorSpaces(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ACTIVE);
  for (int i = 0; i < n; ++i) {
    out.emplace_back(cfg->getColorSpaceNameByIndex(OCIO::SEARCH_REFERENCE_SPACE_ALL,
                                                   OCIO::COLORSPACE_ACTIVE, i));
  }
  return out;
}

std::string ColorPipeline::default_display() const {
  return m_impl->config->getDefaultDisplay();
}

std::string ColorPipeline::default_view(const std::string& display) const {
  const std::vector<std::string> all = displays();
  const std::string* d = find_name(all, display);
  if (!d) throw_unknown("display", display, all, describe());
  return m_impl->config->getDefaultView(d->c_str());
}

ColorPipeline::Processor ColorPipeline::processor(const OutputTransform& output) const {
  const auto& cfg = m_impl->config;
  Processor result;
  result.m_source = m_linear_source;
  OCIO::ConstProcessorRcPtr proc;
  try {
    if (!output.colorspace.empty()) {
      if (!output.display.empty() || !output.view.empty()) {
        throw NameError(
            "an output colour space (\"" + output.colorspace + "\") excludes a display/view",
            "give one or the other", output.display.empty() ? output.view_loc : output.display_loc);
      }
      auto cs = cfg->getColorSpace(output.colorspace.c_str());  // also finds aliases
      if (!cs) {
        throw_unknown("colour space", output.colorspace, colorspaces(), describe(),
                      output.colorspace_loc);
      }
      result.m_resolved.colorspace = cs->getName();
      result.m_label = cs->getName();
      result.m_encoded = cs->getName();
      proc = cfg->getProcessor(m_linear_source.c_str(), cs->getName());
      result.m_scene_linear = cs->getReferenceSpaceType() == OCIO::REFERENCE_SPACE_SCENE &&
                              !cs->isData() && is_linear(*proc->getDefaultCPUProcessor());
    } else {
      const std::vector<std::string> all = displays();
      const std::string display = output.display.empty() ? default_display() : output.display;
      const std::string* d = find_name(all, display);
      if (!d) throw_unknown("display", display, all, describe(), output.display_loc);
      const std::vector<std::string> vs = views(*d);
      const std::string view = output.view.empty() ? default_view(*d) : output.view;
      const std::string* v = find_name(vs, view);
      if (!v) {
        throw_unknown("view", view, vs, describe() + " for display \"" + *d + "\"",
                      output.view_loc);
      }
      result.m_resolved.display = *d;
      result.m_resolved.view = *v;
      result.m_label = *d + " / " + *v;
      result.m_encoded = cfg->getDisplayViewColorSpaceName(d->c_str(), v->c_str());
      // A shared view (the ASWF configs') may end in the colour space named like its display.
      if (result.m_encoded == OCIO::OCIO_VIEW_USE_DISPLAY_NAME) result.m_encoded = *d;
      auto dvt = OCIO::DisplayViewTransform::Create();
      dvt->setSrc(m_linear_source.c_str());
      dvt->setDisplay(d->c_str());
      dvt->setView(v->c_str());
      proc = cfg->getProcessor(dvt);
    }
    result.m_impl =
        std::make_shared<const Processor::Impl>(Processor::Impl{proc->getDefaultCPUProcessor()});
  } catch (const OCIO::Exception& e) {
    throw Error("cannot make the OCIO processor " + m_linear_source + " -> " +
                (result.m_label.empty() ? "?" : result.m_label) + " with " + describe() + ": " +
                e.what());
  }
  return result;
}

std::optional<ColorPipeline::Processor> ColorPipeline::processor(const OutputTransform& output,
                                                                 Diagnostics& diags) const {
  try {
    return processor(output);
  } catch (const NameError& e) {
    diags.error(e.loc, e.message, e.hint);
  } catch (const Error& e) {
    // OCIO refused a transform between names it knows: report it at the first name given.
    const FileLoc loc = !output.colorspace.empty() ? output.colorspace_loc
                        : !output.display.empty()  ? output.display_loc
                                                   : output.view_loc;
    diags.error(loc, e.what());
  }
  return std::nullopt;
}

std::optional<ColorPipeline> ColorPipeline::open(const std::string& config_path,
                                                 const std::string& env_ocio, Diagnostics& diags) {
  try {
    return open(config_path, env_ocio);
  } catch (const Error& e) {
    diags.error(kNoLoc, e.what());
  }
  return std::nullopt;
}

std::string ColorPipeline::serialize() const {
  std::ostringstream os;
  try {
    m_impl->config->serialize(os);
  } catch (const OCIO::Exception& e) {
    throw Error("cannot serialize " + describe() + ": " + e.what());
  }
  return os.str();
}

std::string ocio_version() {
  return OCIO::GetVersion();
}

void silence_ocio_logging() {
  OCIO::SetLoggingLevel(OCIO::LOGGING_LEVEL_NONE);
}

void ColorPipeline::Processor::apply_rgba(float* rgba, size_t pixel_count) const {
  if (pixel_count == 0) return;
  OCIO::PackedImageDesc desc(rgba, long(pixel_count), 1, 4);
  m_impl->cpu->apply(desc);
}

void ColorPipeline::Processor::apply_rgb(float* rgb, size_t pixel_count) const {
  if (pixel_count == 0) return;
  OCIO::PackedImageDesc desc(rgb, long(pixel_count), 1, 3);
  m_impl->cpu->apply(desc);
}

void ColorPipeline::Processor::apply(FloatImage& image) const {
  const size_t count = size_t(image.width) * size_t(image.height);
  if (image.pixels.size() != count * size_t(image.channels())) {
    throw Error("cannot colour-convert a malformed image (" + std::to_string(image.pixels.size()) +
                " samples for " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                "x" + std::to_string(image.channels()) + ")");
  }
  int index[3] = {-1, -1, -1};
  const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < image.channels(); ++c) {
    for (int k = 0; k < 3; ++k) {
      if (image.channel_names[size_t(c)] == names[k]) index[k] = c;
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (index[k] < 0) {
      throw Error(std::string("cannot colour-convert an image without a \"") + names[k] +
                  "\" channel");
    }
  }
  // OCIO's CPU processor transforms each pixel on its own, so a pixel equal (bit for bit) to
  // the one before it gets that pixel's result: runs of background are transformed once.
  const size_t stride = size_t(image.channels());
  const size_t chunk = std::min(count, kApplyChunkPixels);
  std::vector<float> rgb(3 * chunk);
  std::vector<uint32_t> slot(chunk);  // pixel i of the chunk -> its entry in `rgb`
  for (size_t start = 0; start < count; start += kApplyChunkPixels) {
    const size_t n = std::min(kApplyChunkPixels, count - start);
    float* px = image.pixels.data() + start * stride;
    size_t m = 0;
    for (size_t i = 0; i < n; ++i) {
      float in[3];
      for (int k = 0; k < 3; ++k) in[k] = px[i * stride + size_t(index[k])];
      if (m == 0 || std::memcmp(in, &rgb[3 * (m - 1)], sizeof in) != 0) {
        std::memcpy(&rgb[3 * m], in, sizeof in);
        ++m;
      }
      slot[i] = uint32_t(m - 1);
    }
    apply_rgb(rgb.data(), m);
    for (size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k)
        px[i * stride + size_t(index[k])] = rgb[3 * size_t(slot[i]) + size_t(k)];
    }
  }
}

}  // namespace glint::color
