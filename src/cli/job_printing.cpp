#include "cli/job_printing.h"

#include <cstdio>
#include <cstdlib>

#include "cli/commands.h"

namespace glint::cli {

bool parse_sets(const std::vector<std::string>& sets, std::vector<scene::ParamOverride>& out) {
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::fprintf(stderr,
                   "glint: error: --set expects NAME=VALUE, got \"%s\"\n"
                   "hint: for example --set shininess=64\n",
                   s.c_str());
      return false;
    }
    out.push_back({s.substr(0, eq), s.substr(eq + 1)});
  }
  return true;
}

std::string env_ocio() {
  const char* env = std::getenv("OCIO");
  return env ? env : "";
}

void print_diagnostics(const batch::JobResult& result) {
  std::string text;
  for (const Diagnostic& d : result.diagnostics.items()) {
    if (d.loc.file == FileLoc::kNoFile) text += "glint: ";
    text += format_diagnostic(d, result.sources);
  }
  const Diagnostics& all = result.diagnostics;
  size_t kept = 0;
  for (const Diagnostic& d : all.items()) kept += d.severity == Severity::error;
  if (all.error_count() > kept) {
    text += std::to_string(all.error_count()) + " errors generated.\n";
  }
  std::fwrite(text.data(), 1, text.size(), stderr);
}

int exit_code(batch::JobStatus status) {
  switch (status) {
    case batch::JobStatus::ok:
      return kExitOk;
    case batch::JobStatus::runtime_failure:
      return kExitRuntime;
    case batch::JobStatus::scene_error:
      break;
  }
  return kExitScene;
}

int combined_exit_code(const std::vector<batch::JobStatus>& statuses) {
  int code = kExitOk;
  for (batch::JobStatus s : statuses) {
    const int c = exit_code(s);
    if (c == kExitScene || (c == kExitRuntime && code == kExitOk)) code = c;
  }
  return code;
}

}  // namespace glint::cli
