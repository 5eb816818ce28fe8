// Finds and loads the OpenImageIO module (io/oiio_module.h) with dlopen, once per process.
// Never unloads it: OIIO keeps threads and static objects alive until exit.
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "glint/io/oiio_version.h"
#include "io/oiio_module.h"

// Set by CMakeLists.txt: the installed module's folder relative to the installed executable's,
// and the module's path in this build tree.
#ifndef GLINT_OIIO_MODULE_RELDIR
#define GLINT_OIIO_MODULE_RELDIR "../lib/glint"
#endif
#ifndef GLINT_OIIO_MODULE_BUILD_PATH
#define GLINT_OIIO_MODULE_BUILD_PATH ""
#endif
// The OpenImageIO version the module is built against (pkg-config's).
#ifndef GLINT_OIIO_VERSION
#define GLINT_OIIO_VERSION "unknown"
#endif

namespace glint::io {

namespace fs = std::filesystem;

namespace {

struct Loaded {
  const OiioModule* module = nullptr;
  std::string why;  // when module is null
};

// Where to look, in order, without duplicates.
std::vector<std::string> candidates() {
  if (const char* env = std::getenv(kOiioModuleEnv); env != nullptr && *env != '\0') {
    return {env};
  }
  std::vector<std::string> paths;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    paths.push_back((exe.parent_path() / kOiioModuleFile).string());
    paths.push_back((exe.parent_path() / GLINT_OIIO_MODULE_RELDIR / kOiioModuleFile)
                        .lexically_normal()
                        .string());
  }
  const std::string build = GLINT_OIIO_MODULE_BUILD_PATH;
  if (!build.empty() && (paths.empty() || (build != paths[0] && build != paths[1]))) {
    paths.push_back(build);
  }
  return paths;
}

// The module at `path`, or null with the reason (naming the path) in `why`.
const OiioModule* load_from(const std::string& path, std::string& why) {
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* e = ::dlerror();
    why = e != nullptr ? e : path + ": dlopen failed";
    return nullptr;
  }
  using Entry = const OiioModule* (*)();
  const auto entry = reinterpret_cast<Entry>(::dlsym(handle, kOiioModuleSymbol));
  if (entry == nullptr) {
    why = path + ": no symbol " + kOiioModuleSymbol;
    return nullptr;
  }
  const OiioModule* m = entry();
  if (m == nullptr || m->abi != kOiioModuleAbi || m->size != sizeof(OiioModule)) {
    why = path + ": built for another glint (module ABI " + std::to_string(m ? m->abi : 0) +
          ", this glint needs " + std::to_string(kOiioModuleAbi) + ")";
    return nullptr;
  }
  return m;
}

Loaded load() {
  const char* env = std::getenv(kOiioModuleEnv);
  const bool named = env != nullptr && *env != '\0';
  std::string reasons;
  for (const std::string& path : candidates()) {
    std::string why;
    if (const OiioModule* m = load_from(path, why)) return {m, {}};
    reasons += (reasons.empty() ? "" : "; ") + why;
  }
  if (reasons.empty()) reasons = std::string("no place to look for ") + kOiioModuleFile;
  if (named)
    return {nullptr,
            "cannot load the image module ($" + std::string(kOiioModuleEnv) + "): " + reasons};
  return {nullptr, "cannot load the image module: " + reasons + " (set " + kOiioModuleEnv +
                       " to the path of " + kOiioModuleFile + ")"};
}

}  // namespace

const char* oiio_build_version() {
  return GLINT_OIIO_VERSION;
}

const OiioModule* oiio_module(std::string& why) {
  static const Loaded loaded = load();  // thread-safe, once
  if (loaded.module == nullptr) why = loaded.why;
  return loaded.module;
}

}  // namespace glint::io
