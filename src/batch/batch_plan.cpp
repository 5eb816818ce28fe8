#include "glint/batch/batch_plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <map>
#include <set>
#include <system_error>

#include "glint/core/source_manager.h"
#include "glint/parse/lexer.h"
#include "glint/parse/parser.h"

namespace glint::batch {

namespace fs = std::filesystem;

namespace {

// The folder name whose files are include-only.
constexpr const char* kIncludeFolder = "include";

std::string canonical(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal().string() : c.string();
}

struct Candidate {
  std::string path;
  std::string output_dir;
  std::string stem_key;  // OUTDIR/REL/STEM: two scenes with one key would overwrite
  bool from_folder = false;
};

// The canonical paths of every file `scene` includes, directly or not. Parse errors are the
// job's to report later; here only the files matter.
void add_includes(const std::string& scene, std::set<std::string>& included) {
  SourceManager sources;
  std::string error;
  const std::optional<uint32_t> file = sources.load(scene, kNoLoc, parse::kMaxSourceBytes, error);
  if (!file) return;
  Diagnostics ignored;
  parse::parse_document(*file, sources, ignored);
  for (uint32_t f = 0; f < sources.file_count(); ++f) {
    if (f != *file && sources.included_from(f).file != FileLoc::kNoFile) {
      included.insert(canonical(sources.name(f)));
    }
  }
}

bool under_include_folder(const fs::path& relative) {
  for (const fs::path& part : relative.parent_path()) {
    if (part == kIncludeFolder) return true;
  }
  return false;
}

bool parse_int(std::string_view text, long& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty();
}

}  // namespace

BatchPlan plan_batch(const std::vector<std::string>& paths, const std::string& out_dir,
                     Diagnostics& diags) {
  const fs::path out(out_dir);
  std::vector<Candidate> found;
  BatchPlan plan;
  for (const std::string& arg : paths) {
    std::error_code ec;
    if (fs::is_directory(arg, ec)) {
      std::vector<fs::path> rel;
      fs::recursive_directory_iterator it(arg, fs::directory_options::follow_directory_symlink, ec);
      for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        std::error_code ec2;
        if (it->path().extension() == ".glint" && it->is_regular_file(ec2)) {
          rel.push_back(it->path().lexically_relative(arg));
        }
      }
      if (ec) diags.error(kNoLoc, fmt::format("cannot read folder \"{}\": {}", arg, ec.message()));
      std::sort(rel.begin(), rel.end(),
                [](const fs::path& a, const fs::path& b) { return a.string() < b.string(); });
      for (const fs::path& r : rel) {
        const std::string path = (fs::path(arg) / r).string();
        if (under_include_folder(r)) {
          plan.include_only.push_back(path);
          continue;
        }
        const fs::path dir = (out / r.parent_path() / "").lexically_normal();
        found.push_back({path, dir.string(), (dir / r.stem()).string(), true});
      }
    } else if (fs::exists(arg, ec)) {
      const fs::path dir = (out / "").lexically_normal();
      found.push_back({arg, dir.string(), (dir / fs::path(arg).stem()).string(), false});
    } else {
      diags.error(kNoLoc, fmt::format("batch: no such file or folder \"{}\"", arg));
    }
  }

  std::set<std::string> included;
  for (const Candidate& c : found) add_includes(c.path, included);

  std::set<std::string> seen;
  std::map<std::string, std::string> stems;  // stem key -> the scene that has it
  for (const Candidate& c : found) {
    const std::string key = canonical(c.path);
    if (c.from_folder && included.count(key)) {
      plan.include_only.push_back(c.path);
      continue;
    }
    if (!seen.insert(key).second) continue;
    const auto [it, fresh] = stems.emplace(c.stem_key, c.path);
    if (!fresh) {
      diags.error(kNoLoc,
                  fmt::format("batch: \"{}\" and \"{}\" would both write {}.*", it->second, c.path,
                              c.stem_key),
                  "render one of them in its own batch, or rename it");
      continue;
    }
    plan.scenes.push_back({c.path, c.output_dir});
  }
  return plan;
}

std::optional<Shard> parse_shard(const std::string& text, std::string& error) {
  const size_t slash = text.find('/');
  long k = 0, n = 0;
  if (slash == std::string::npos || !parse_int(std::string_view(text).substr(0, slash), k) ||
      !parse_int(std::string_view(text).substr(slash + 1), n)) {
    error = fmt::format("--shard expects K/N, got \"{}\"", text);
    return std::nullopt;
  }
  if (n < 1 || n > kMaxShards || k < 1 || k > n) {
    error = fmt::format("--shard {}: K must be 1 to N and N 1 to {}", text, kMaxShards);
    return std::nullopt;
  }
  return Shard{int(k), int(n)};
}

std::optional<Shard> shard_from_slurm(const char* id, const char* count, const char* min,
                                      const char* step, std::string& error) {
  if (!id || !count) return std::nullopt;
  long i = 0, n = 0, lo = 0, st = 1;
  if (!parse_int(id, i) || !parse_int(count, n) || (min && !parse_int(min, lo)) ||
      (step && !parse_int(step, st)) || st < 1 || i < lo || (i - lo) % st != 0) {
    error = fmt::format(
        "SLURM_ARRAY_TASK_ID={} SLURM_ARRAY_TASK_COUNT={} SLURM_ARRAY_TASK_MIN={} "
        "SLURM_ARRAY_TASK_STEP={} is not a shard",
        id, count, min ? min : "(unset)", step ? step : "(unset)");
    return std::nullopt;
  }
  const long k = (i - lo) / st + 1;
  if (n < 1 || n > kMaxShards || k > n) {
    error = fmt::format("Slurm array task {} is not one of {} tasks", i, n);
    return std::nullopt;
  }
  return Shard{int(k), int(n)};
}

bool in_shard(size_t job_index, const Shard& shard) {
  return job_index % size_t(shard.count) == size_t(shard.index - 1);
}

int threads_per_job(int total_threads, int jobs) {
  return std::max(1, total_threads / std::max(1, jobs));
}

}  // namespace glint::batch
