// Which scenes a `glint batch` renders, where each one's images go, and which of them this
// process renders (--shard, Slurm arrays). Reads the folders and parses scenes for their
// includes; renders nothing and creates nothing.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "glint/core/diagnostic.h"

namespace glint::batch {

struct BatchScene {
  std::string scene_path;  // as found: a named file as given, ROOT/REL for a folder's
  std::string output_dir;  // OUTDIR/REL_DIR/ (with the slash): the -o of the scene's job
};

struct BatchPlan {
  std::vector<BatchScene> scenes;         // in job order: arguments in order, folders sorted
  std::vector<std::string> include_only;  // found in folders, skipped by the include rule
};

// The rules (README "glint batch", format/SPEC.md "Batches"):
//   - a named file is a scene; a named folder contributes every `*.glint` file under it,
//     recursively, in byte order of the path relative to the folder;
//   - a folder's file is include-only, and skipped, when a folder between the named folder
//     and the file is named `include`, or when a scene of the batch includes it (directly or
//     through other includes);
//   - a file found twice (same canonical path) is rendered once, at its first place;
//   - a named file's images go to OUTDIR/, a folder's file REL/x.glint to OUTDIR/REL/;
//   - two scenes whose stems would give the same OUTDIR/REL/STEM are an error, as is a path
//     that does not exist.
// Errors go to `diags` (no location: command-line input).
BatchPlan plan_batch(const std::vector<std::string>& paths, const std::string& out_dir,
                     Diagnostics& diags);

// Shard K of N (1 <= K <= N): this process renders job i (0-based, in BatchPlan order)
// when i mod N == K - 1. Contiguous ranges would give one shard all of a slow folder.
struct Shard {
  int index = 1;  // K
  int count = 1;  // N
};

// Longest shard count accepted: Slurm's default MaxArraySize is 1001.
inline constexpr int kMaxShards = 1000000;

// "K/N"; nullopt and `error` set when malformed or out of range.
std::optional<Shard> parse_shard(const std::string& text, std::string& error);

// The shard of a Slurm array task from SLURM_ARRAY_TASK_ID, _COUNT, _MIN and _STEP (each
// null when unset): K = (ID - MIN) / STEP + 1, N = COUNT. nullopt with `error` empty when
// ID or COUNT is unset; with `error` set when they are malformed.
std::optional<Shard> shard_from_slurm(const char* id, const char* count, const char* min,
                                      const char* step, std::string& error);

bool in_shard(size_t job_index, const Shard& shard);

// The one place that splits cores between concurrent jobs: with `jobs` jobs at once and
// `total_threads` threads in all, each job's render gets max(1, total_threads / jobs) tile
// threads, so jobs x threads never exceeds the total (unless jobs > total_threads).
int threads_per_job(int total_threads, int jobs);

}  // namespace glint::batch
