// The one file that talks to OpenSSL (its EVP digest interface).
#include "glint/batch/input_hash.h"

#include <openssl/evp.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <new>
#include <set>
#include <string_view>

#include "glint/core/version.h"

namespace glint::batch {

namespace {

// Pseudo-files of the SourceManager ("<--set>") are named in angle brackets.
bool is_pseudo_file(const std::string& name) {
  return !name.empty() && name.front() == '<';
}

// SHA-256 over length-prefixed pieces.
class Sha256 {
 public:
  Sha256() : m_ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free) {
    if (!m_ctx || EVP_DigestInit_ex(m_ctx.get(), EVP_sha256(), nullptr) != 1) {
      throw std::bad_alloc();  // OpenSSL fails only when it cannot allocate
    }
  }

  void piece(std::string_view tag, std::string_view bytes) {
    raw(tag);
    raw(":");
    raw(std::to_string(bytes.size()));
    raw(":");
    raw(bytes);
  }

  std::string hex() {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int n = 0;
    EVP_DigestFinal_ex(m_ctx.get(), digest, &n);
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string out;
    for (unsigned int i = 0; i < n; ++i) {
      out += kDigits[digest[i] >> 4];
      out += kDigits[digest[i] & 15];
    }
    return out;
  }

  void raw(std::string_view bytes) { EVP_DigestUpdate(m_ctx.get(), bytes.data(), bytes.size()); }

 private:
  std::unique_ptr<EVP_MD_CTX, void (*)(EVP_MD_CTX*)> m_ctx;
};

}  // namespace

std::vector<std::string> scene_inputs(const SourceManager& sources, const Scene& scene) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (uint32_t f = 0; f < sources.file_count(); ++f) {
    const std::string& name = sources.name(f);
    if (!is_pseudo_file(name) && seen.insert(name).second) out.push_back(name);
  }
  for (const std::string& name : scene.input_files) {
    if (seen.insert(name).second) out.push_back(name);
  }
  return out;
}

std::string input_hash(const SourceManager& sources, const Scene& scene,
                       const std::string& settings) {
  Sha256 h;
  h.piece("glint", kVersion);
  // --set texts are covered by the resolved parameters: `--set g=0.5` of a scene whose g is
  // 0.5 is the same image, and hashes the same.
  for (uint32_t f = 0; f < sources.file_count(); ++f) {
    if (!is_pseudo_file(sources.name(f))) h.piece("source", sources.text(f));
  }
  for (const std::string& name : scene.input_files) {
    std::ifstream in(name, std::ios::binary);
    if (!in) {
      h.piece("unreadable", "");
      continue;
    }
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    h.piece("input", bytes);
  }
  for (const auto& [name, value] : scene.params) {
    h.piece("param", name);
    h.piece("value", value);
  }
  h.piece("settings", settings);
  return h.hex();
}

std::string sha256_hex(const std::string& bytes) {
  Sha256 h;
  h.raw(bytes);
  return h.hex();
}

}  // namespace glint::batch
