// The batch's planning rules on real folders (order, include rule, mirroring, collisions),
// shards and Slurm arrays, the thread split, and the input hash behind the up-to-date check.
#include "glint/batch/batch_plan.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "glint/batch/batch_run.h"
#include "glint/batch/input_hash.h"
#include "glint/batch/job.h"
#include "glint/io/image_writer.h"

namespace fs = std::filesystem;

namespace glint::batch {
namespace {

const char* kTiny = R"(glint 1
image { size 32 24 }
camera { position [0 0 3] }
light l point { position [0 0 5] }
object o { icosphere 1  material { diffuse [0.5 0.5 0.5] } }
)";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(GLINT_BINARY_DIR) / "batch_plan_test" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::vector<std::string> scenes_of(const BatchPlan& plan) {
  std::vector<std::string> out;
  for (const BatchScene& s : plan.scenes) out.push_back(s.scene_path + " -> " + s.output_dir);
  return out;
}

TEST(PlanBatch, FoldersSortedMirroredAndIncludesSkipped) {
  const fs::path d = scratch("rules");
  const std::string root = (d / "sc").string();
  write(d / "sc/b.glint", kTiny);
  write(d / "sc/a.glint", std::string("glint 1\ninclude \"parts/lights.glint\"\n") + kTiny);
  write(d / "sc/parts/lights.glint", "glint 1\n");    // included by a.glint: skipped
  write(d / "sc/include/common.glint", "glint 1\n");  // under include/: skipped
  write(d / "sc/z/include/deep.glint", "glint 1\n");  // under include/ anywhere: skipped
  write(d / "sc/z/c.glint", kTiny);
  write(d / "sc/notes.txt", "not a scene");
  write(d / "one.glint", kTiny);
  Diagnostics diags;
  const BatchPlan plan =
      plan_batch({root, (d / "one.glint").string(), root + "/b.glint"}, "out", diags);
  EXPECT_EQ(format_diagnostics(diags, SourceManager()), "");
  // The named file one.glint goes to out/; b.glint found twice is rendered once.
  EXPECT_EQ(scenes_of(plan), (std::vector<std::string>{
                                 root + "/a.glint -> out/",
                                 root + "/b.glint -> out/",
                                 root + "/z/c.glint -> out/z/",
                                 (d / "one.glint").string() + " -> out/",
                             }));
  EXPECT_EQ(std::set<std::string>(plan.include_only.begin(), plan.include_only.end()),
            (std::set<std::string>{root + "/include/common.glint", root + "/z/include/deep.glint",
                                   root + "/parts/lights.glint"}));
}

TEST(PlanBatch, CollisionsAndMissingPathsAreErrors) {
  const fs::path d = scratch("collide");
  write(d / "x/s.glint", kTiny);
  write(d / "y/s.glint", kTiny);
  Diagnostics diags;
  const BatchPlan plan =
      plan_batch({(d / "x/s.glint").string(), (d / "y/s.glint").string(), (d / "nope").string()},
                 "out", diags);
  EXPECT_EQ(format_diagnostics(diags, SourceManager()),
            "error: batch: no such file or folder \"" + (d / "nope").string() +
                "\"\n"
                "error: batch: \"" +
                (d / "x/s.glint").string() + "\" and \"" + (d / "y/s.glint").string() +
                "\" would both write out/s.*\n"
                "hint: render one of them in its own batch, or rename it\n");
  ASSERT_EQ(plan.scenes.size(), 1u);
}

TEST(Shard, ParsesKOverN) {
  std::string error;
  const auto s = parse_shard("2/3", error);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 2);
  EXPECT_EQ(s->count, 3);
  for (const char* bad : {"0/3", "4/3", "1/0", "x/3", "1/", "13", "1/3x", "-1/3"}) {
    error.clear();
    EXPECT_FALSE(parse_shard(bad, error)) << bad;
    EXPECT_FALSE(error.empty()) << bad;
  }
  parse_shard("3", error);
  EXPECT_EQ(error, "--shard expects K/N, got \"3\"");
}

TEST(Shard, EveryJobExactlyOnce) {
  for (int n = 1; n <= 5; ++n) {
    for (size_t job = 0; job < 23; ++job) {
      int owners = 0;
      for (int k = 1; k <= n; ++k) owners += in_shard(job, Shard{k, n});
      EXPECT_EQ(owners, 1);
      EXPECT_TRUE(in_shard(job, Shard{int(job % size_t(n)) + 1, n}));
    }
  }
}

TEST(Shard, FromSlurmArrayVariables) {
  std::string error;
  EXPECT_FALSE(shard_from_slurm(nullptr, nullptr, nullptr, nullptr, error));
  EXPECT_EQ(error, "");
  EXPECT_FALSE(shard_from_slurm("3", nullptr, nullptr, nullptr, error));
  EXPECT_EQ(error, "");
  auto s = shard_from_slurm("0", "3", "0", "1", error);  // --array=0-2
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 1);
  EXPECT_EQ(s->count, 3);
  s = shard_from_slurm("7", "4", "1", "2", error);  // --array=1-7:2: tasks 1 3 5 7
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 4);
  EXPECT_EQ(s->count, 4);
  s = shard_from_slurm("3", "3", nullptr, nullptr, error);  // no MIN: from 0, so 4th of 3
  EXPECT_FALSE(s);
  EXPECT_EQ(error, "Slurm array task 3 is not one of 3 tasks");
  error.clear();
  EXPECT_FALSE(shard_from_slurm("a", "3", nullptr, nullptr, error));
  EXPECT_EQ(error,
            "SLURM_ARRAY_TASK_ID=a SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=(unset) "
            "SLURM_ARRAY_TASK_STEP=(unset) is not a shard");
}

TEST(ThreadsPerJob, NeverOversubscribes) {
  EXPECT_EQ(threads_per_job(16, 1), 16);
  EXPECT_EQ(threads_per_job(16, 4), 4);
  EXPECT_EQ(threads_per_job(16, 3), 5);
  EXPECT_EQ(threads_per_job(2, 2), 1);
  EXPECT_EQ(threads_per_job(2, 8), 1);
  for (int total = 1; total <= 32; ++total) {
    for (int jobs = 1; jobs <= total; ++jobs) {
      EXPECT_LE(threads_per_job(total, jobs) * jobs, total);
    }
  }
}

TEST(InputHash, Sha256KnownAnswers) {
  // FIPS 180-2 test vectors.
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

// The input hash of a rendered job, with `edit` applied to the job first.
std::string hash_of(const fs::path& dir, const std::string& scene, Job job = {}) {
  write(dir / "s.glint", scene);
  job.scene_path = (dir / "s.glint").string();
  job.outputs = {(dir / "s.png").string()};
  const JobResult r = run_job(job);
  EXPECT_EQ(format_diagnostics(r.diagnostics, r.sources), "");
  return r.input_hash;
}

TEST(InputHash, CoversIncludesParametersAndSettingsButNotNames) {
  const fs::path d = scratch("hash");
  const std::string scene = std::string(kTiny) +
                            "include \"inc.glint\"\n"
                            "object p { icosphere 1  material { diffuse [$g $g $g] } }\n";
  write(d / "inc.glint", "glint 1\nparam g = 0.25\n");
  const std::string base = hash_of(d, scene);
  ASSERT_EQ(base.size(), 64u);
  EXPECT_EQ(hash_of(d, scene), base);

  // A renamed folder keeps its hash.
  fs::create_directories(d / "moved");
  write(d / "moved/inc.glint", "glint 1\nparam g = 0.25\n");
  EXPECT_EQ(hash_of(d / "moved", scene), base);

  Job set;
  set.overrides = {{"g", "0.5"}};
  EXPECT_NE(hash_of(d, scene, set), base);
  Job depth;
  depth.bit_depth = 16;
  EXPECT_NE(hash_of(d, scene, depth), base);
  Job layers;
  layers.debug_layers = true;
  EXPECT_NE(hash_of(d, scene, layers), base);
  write(d / "inc.glint", "glint 1\nparam g = 0.3\n");
  EXPECT_NE(hash_of(d, scene), base);
}

TEST(InputHash, CoversInputFilesAndDepsListsThem) {
  const fs::path d = scratch("inputs");
  write(d / "s.glint", kTiny);
  write(d / "height.bin", "one");
  SourceManager sources;
  sources.add((d / "s.glint").string(), kTiny);
  sources.add("<--set>", "g=1");
  Scene scene;
  scene.input_files = {(d / "height.bin").string(), (d / "height.bin").string()};
  const std::string h1 = input_hash(sources, scene, "");
  write(d / "height.bin", "two");
  EXPECT_NE(input_hash(sources, scene, ""), h1);
  EXPECT_NE(input_hash(sources, scene, "x"), input_hash(sources, scene, ""));
  EXPECT_EQ(scene_inputs(sources, scene),
            (std::vector<std::string>{(d / "s.glint").string(), (d / "height.bin").string()}));
}

TEST(UpToDate, SkipsWhenEveryOutputHasTheHash) {
  const fs::path d = scratch("uptodate");
  write(d / "s.glint", kTiny);
  Job job;
  job.scene_path = (d / "s.glint").string();
  job.outputs = {(d / "out/").string(), (d / "out/s.exr").string()};
  job.skip_up_to_date = true;
  job.create_directories = true;
  JobResult first = run_job(job);
  ASSERT_EQ(format_diagnostics(first.diagnostics, first.sources), "");
  EXPECT_TRUE(first.rendered);
  EXPECT_FALSE(first.up_to_date);
  const io::ImageFileInfo info = io::read_image_info((d / "out/s.png").string());
  bool recorded = false;
  for (const auto& [k, v] : info.metadata)
    recorded |= k == "glint:input_hash" && v == first.input_hash;
  EXPECT_TRUE(recorded);

  JobResult second = run_job(job);
  EXPECT_FALSE(second.rendered);
  EXPECT_TRUE(second.up_to_date);
  ASSERT_EQ(second.outputs.size(), 2u);
  EXPECT_EQ(second.outputs[0].status, OutputStatus::up_to_date);
  EXPECT_EQ(second.outputs[1].status, OutputStatus::up_to_date);

  fs::remove(d / "out/s.exr");  // one output missing: render again
  EXPECT_TRUE(run_job(job).rendered);
  job.skip_up_to_date = false;  // --force
  EXPECT_TRUE(run_job(job).rendered);
  write(d / "s.glint", std::string(kTiny) + "light k point { position [1 1 1] }\n");
  job.skip_up_to_date = true;
  EXPECT_TRUE(run_job(job).rendered);
}

TEST(RunJobs, ConcurrentJobsGiveTheSameImagesAndEveryCallbackOnce) {
  const fs::path d = scratch("concurrent");
  std::vector<Job> jobs;
  for (int i = 0; i < 6; ++i) {
    Job job;
    job.scene_path = (d / fmt::format("s{}.glint", i)).string();
    write(job.scene_path, std::string(kTiny) + "light k" + std::to_string(i) +
                              " point { position [" + std::to_string(i) + " 1 4] }\n");
    job.outputs = {(d / ("j1-" + std::to_string(i) + ".exr")).string()};
    jobs.push_back(job);
  }
  std::vector<int> started(jobs.size()), finished(jobs.size());
  run_jobs(jobs, 1, nullptr, nullptr);
  std::vector<Job> parallel_jobs = jobs;
  for (size_t i = 0; i < jobs.size(); ++i) {
    parallel_jobs[i].outputs = {(d / ("j3-" + std::to_string(i) + ".exr")).string()};
    parallel_jobs[i].threads = threads_per_job(2, 3);
  }
  run_jobs(
      parallel_jobs, 3, [&](size_t i) { ++started[i]; },
      [&](size_t i, JobResult& r, double) {
        ++finished[i];
        EXPECT_EQ(r.status, JobStatus::ok);
      });
  for (size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(started[i], 1);
    EXPECT_EQ(finished[i], 1);
    const FloatImage a = io::read_image(jobs[i].outputs[0]);
    const FloatImage b = io::read_image(parallel_jobs[i].outputs[0]);
    EXPECT_EQ(a.pixels, b.pixels) << i;
  }
}

TEST(Report, JsonHasEveryField) {
  ReportEntry ok{"a.glint", "rendered", {"out/a.png"}, {{"g", "0.5"}}, 0.5, 80, ""};
  ReportEntry bad{"b.glint", "failed", {}, {}, 0.25, 0, "b.glint:3:1: error: x"};
  EXPECT_EQ(report_json({ok, bad}), R"({
  "glint_version": "0.1.0",
  "jobs": [
    {
      "scene": "a.glint",
      "status": "rendered",
      "outputs": [
        "out/a.png"
      ],
      "parameters": {
        "g": "0.5"
      },
      "seconds": 0.5,
      "triangles": 80
    },
    {
      "scene": "b.glint",
      "status": "failed",
      "outputs": [],
      "parameters": {},
      "seconds": 0.25,
      "triangles": 0,
      "error": "b.glint:3:1: error: x"
    }
  ],
  "rendered": 1,
  "up_to_date": 0,
  "failed": 1
}
)");
}

}  // namespace
}  // namespace glint::batch
