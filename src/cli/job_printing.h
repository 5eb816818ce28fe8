// Shared by the subcommands: turns --set flags into overrides, prints a job's diagnostics, and
// maps job statuses to exit codes.
#pragma once

#include <string>
#include <vector>

#include "cli/commands.h"
#include "glint/batch/job.h"
#include "glint/scene/build.h"

namespace glint::cli {

// Splits NAME=VALUE; returns false (and prints why) when a flag has no '=' or no name.
bool parse_sets(const std::vector<std::string>& sets, std::vector<scene::ParamOverride>& out);

// The job every scene of a render or batch starts from; false (printed why) on a bad --set.
bool job_from_flags(const RenderFlags& flags, batch::Job& job);

// The first error of `result` as one line ("FILE:L:C: error: MESSAGE"), or empty.
std::string first_error(const batch::JobResult& result);

// Prints the "wrote PATH" lines of `result` to stdout.
void print_written(const batch::JobResult& result);

// What --verbose prints about a rendered job.
void print_verbose(const std::string& scene_path, const batch::JobResult& result);

// The value of $OCIO, or empty.
std::string env_ocio();
// The include search path: the -I folders, then those of $GLINT_PATH (colon-separated, empty
// pieces skipped).
std::vector<std::string> include_path(const std::vector<std::string>& flags);

// Prints every diagnostic of `result` to stderr, like a compiler; one without a file is
// prefixed "glint: ". With `scene` not empty (a command given several scenes), a diagnostic
// about a --set value ends in ` (scene "SCENE")`: the same flag is checked against each scene.
void print_diagnostics(const batch::JobResult& result, const std::string& scene = {});
// The same for diagnostics outside a job (format, expand).
void print_diagnostics(const Diagnostics& diags, const SourceManager& sources);

// 0 ok, 1 runtime or I/O failure, 2 scene or usage error.
int exit_code(batch::JobStatus status);

// The exit code of several jobs: 2 if any had a scene error, else 1 if any failed, else 0.
int combined_exit_code(const std::vector<batch::JobStatus>& statuses);

}  // namespace glint::cli
