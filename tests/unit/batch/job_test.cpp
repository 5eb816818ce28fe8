// run_job on real small scenes: every output attempted and reported, statuses, and the exact
// text of its diagnostics (OCIO names located at the misspelled string).
#include "glint/batch/job.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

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
  const fs::path p = fs::path(GLINT_BINARY_DIR) / "batch_test" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

Job tiny_job(const fs::path& dir, const std::string& extra = {}) {
  Job job;
  job.scene_path = (dir / "tiny.glint").string();
  job.scene_text = std::string(kTiny) + extra;
  return job;
}

std::string text(const JobResult& r) {
  return format_diagnostics(r.diagnostics, r.sources);
}

TEST(RunJob, WritesEveryOutput) {
  const fs::path d = scratch("every");
  Job job = tiny_job(d);
  job.outputs = {(d / "a.png").string(), (d / "a.exr").string()};
  const JobResult r = run_job(job);
  EXPECT_EQ(text(r), "");
  EXPECT_EQ(r.status, JobStatus::ok);
  EXPECT_TRUE(r.rendered);
  ASSERT_EQ(r.outputs.size(), 2u);
  EXPECT_EQ(r.outputs[0].path, (d / "a.png").string());
  EXPECT_EQ(r.outputs[0].status, OutputStatus::written);
  EXPECT_EQ(r.outputs[1].status, OutputStatus::written);
  EXPECT_EQ(io::read_image_info((d / "a.png").string()).width, 32);
  EXPECT_EQ(io::read_image_info((d / "a.exr").string()).type, io::PixelType::half);
  EXPECT_EQ(r.scene.width, 32);
  EXPECT_EQ(r.scene.height, 24);
  EXPECT_EQ(r.scene.lights, 1u);
  EXPECT_EQ(r.stats.triangles, r.scene.triangles);
}

// The first output's directory does not exist: it fails before the render, the second is
// still rendered and written, and both are reported.
TEST(RunJob, MissingDirectoryFailsOnlyItsOutput) {
  const fs::path d = scratch("missing");
  Job job = tiny_job(d);
  const std::string bad = (d / "no" / "a.png").string();
  job.outputs = {bad, (d / "b.exr").string()};
  const JobResult r = run_job(job);
  EXPECT_EQ(text(r),
            "error: cannot write \"" + bad + "\": no directory \"" + (d / "no").string() + "\"\n");
  EXPECT_EQ(r.status, JobStatus::runtime_failure);
  ASSERT_EQ(r.outputs.size(), 2u);
  EXPECT_EQ(r.outputs[0].path, bad);
  EXPECT_EQ(r.outputs[0].status, OutputStatus::failed);
  EXPECT_EQ(r.outputs[1].status, OutputStatus::written);
  EXPECT_TRUE(fs::exists(d / "b.exr"));
  EXPECT_FALSE(fs::exists(d / "no"));
}

// The second output's path is a directory, found when the file is renamed into place after
// the render: the first and third outputs are still written.
TEST(RunJob, FailedWriteDoesNotAbandonTheNextOutput) {
  const fs::path d = scratch("blocked");
  fs::create_directories(d / "out" / "tiny.png");  // -o out/ names out/tiny.png: a directory
  Job job = tiny_job(d);
  job.outputs = {(d / "first.png").string(), (d / "out").string() + "/",
                 (d / "third.exr").string()};
  const JobResult r = run_job(job);
  const std::string blocked = (d / "out" / "tiny.png").string();
  const std::string temp =
      (d / "out" / (".tiny.tmp-" + std::to_string(getpid()) + "-0.png")).string();
  EXPECT_EQ(text(r), "error: cannot write \"" + blocked + "\": cannot rename \"" + temp +
                         "\" to it: Is a directory\n");
  EXPECT_EQ(r.status, JobStatus::runtime_failure);
  ASSERT_EQ(r.outputs.size(), 3u);
  EXPECT_EQ(r.outputs[0].status, OutputStatus::written);
  EXPECT_EQ(r.outputs[1].path, blocked);
  EXPECT_EQ(r.outputs[1].status, OutputStatus::failed);
  EXPECT_EQ(r.outputs[2].status, OutputStatus::written);
  EXPECT_TRUE(fs::exists(d / "first.png"));
  EXPECT_TRUE(fs::exists(d / "third.exr"));
  EXPECT_FALSE(fs::exists(temp));  // no temporary file left behind
}

TEST(RunJob, EveryOutputMissingMeansNoRender) {
  const fs::path d = scratch("none");
  Job job = tiny_job(d);
  job.outputs = {(d / "no" / "a.png").string()};
  const JobResult r = run_job(job);
  EXPECT_EQ(r.status, JobStatus::runtime_failure);
  EXPECT_FALSE(r.rendered);
  ASSERT_EQ(r.outputs.size(), 1u);
  EXPECT_EQ(r.outputs[0].status, OutputStatus::failed);
}

TEST(RunJob, SceneErrorsAreSceneErrorsAndWriteNothing) {
  const fs::path d = scratch("scene");
  Job job;
  job.scene_path = (d / "bad.glint").string();
  job.scene_text = "glint 1\nimage { size 0 10 }\n";
  job.outputs = {(d / "x.png").string()};
  const JobResult r = run_job(job);
  EXPECT_EQ(r.status, JobStatus::scene_error);
  EXPECT_FALSE(r.rendered);
  EXPECT_TRUE(r.outputs.empty());
  EXPECT_EQ(text(r).rfind(job.scene_path + ":2:", 0), 0u) << text(r);
  EXPECT_FALSE(fs::exists(d / "x.png"));
}

TEST(RunJob, UsageErrorsStopBeforeTheRender) {
  const fs::path d = scratch("usage");
  Job job = tiny_job(d);
  job.outputs = {(d / "x.bmp").string(), (d / "y.png").string()};
  JobResult r = run_job(job);
  EXPECT_EQ(r.status, JobStatus::scene_error);
  EXPECT_FALSE(r.rendered);
  EXPECT_FALSE(fs::exists(d / "y.png"));
  EXPECT_EQ(text(r), "error: cannot write \"" + (d / "x.bmp").string() +
                         "\": unknown image format\nhint: use .png, .exr, .tif, .tiff, .jpg or "
                         ".jpeg\n");

  job = tiny_job(d);
  job.outputs = {(d / "y.png").string()};
  job.debug_light = "lamp";
  r = run_job(job);
  EXPECT_EQ(r.status, JobStatus::scene_error);
  EXPECT_EQ(text(r), "error: --debug-light: the scene has no light named \"lamp\"\n");
  job.debug_light = "k";
  r = run_job(job);
  EXPECT_EQ(text(r),
            "error: --debug-light: the scene has no light named \"k\"\nhint: did you mean "
            "\"l\"?\n");

  job = tiny_job(d);
  job.outputs = {(d / "y.png").string()};
  job.color.display = "sRGB";
  job.color.view = "Nope";
  r = run_job(job);
  EXPECT_EQ(r.status, JobStatus::scene_error);
  EXPECT_EQ(text(r),
            "error: unknown view \"Nope\" in embedded glint config for display \"sRGB\"\n"
            "hint: valid views: \"Standard\", \"ACES 1.0 - SDR Video\", \"Raw\"\n");
  EXPECT_FALSE(fs::exists(d / "y.png"));
}

TEST(RunJob, UnknownOcioConfigIsARuntimeFailure) {
  const fs::path d = scratch("config");
  Job job = tiny_job(d);
  job.outputs = {(d / "y.png").string()};
  job.color.env_ocio = "/nonexistent/env.ocio";
  const JobResult r = run_job(job);
  EXPECT_EQ(r.status, JobStatus::runtime_failure);
  EXPECT_EQ(text(r),
            "error: cannot load OCIO config \"/nonexistent/env.ocio\" (from $OCIO): no such "
            "file\n");
}

// The output block's names are checked at each string, in check and render mode alike.
TEST(RunJob, OutputBlockNamesAreLocatedAtTheString) {
  const fs::path d = scratch("names");
  Job job = tiny_job(d, "output { display \"sRBG\"  view \"Standard\" }\n");
  job.mode = JobMode::check;
  JobResult r = run_job(job);
  EXPECT_EQ(r.status, JobStatus::scene_error);
  EXPECT_EQ(text(r), job.scene_path +
                         ":6:18: error: unknown display \"sRBG\" in embedded glint config\n"
                         "    6 | output { display \"sRBG\"  view \"Standard\" }\n"
                         "      |                  ^~~~~~\n"
                         "hint: did you mean \"sRGB\"? valid displays: \"sRGB\"\n");

  job = tiny_job(d, "output { file \"o.exr\"  colorspace \"ACEScgg\" }\n");
  job.mode = JobMode::render;
  r = run_job(job);
  EXPECT_EQ(r.status, JobStatus::scene_error);
  EXPECT_FALSE(r.rendered);
  EXPECT_EQ(text(r),
            job.scene_path +
                ":6:35: error: unknown colour space \"ACEScgg\" in embedded glint config\n"
                "    6 | output { file \"o.exr\"  colorspace \"ACEScgg\" }\n"
                "      |                                   ^~~~~~~~~\n"
                "hint: did you mean \"ACEScg\"? valid colour spaces: \"Linear Rec.709 (sRGB)\", "
                "\"ACEScg\", \"ACES2065-1\", \"sRGB - Texture\", \"raw\", \"CIE-XYZ-D65\", "
                "\"sRGB - Display\"\n");
  EXPECT_FALSE(fs::exists(d / "o.exr"));
}

TEST(RunJob, CheckModeRendersNothing) {
  const fs::path d = scratch("check");
  Job job = tiny_job(d, "output { file \"o.png\"  display \"sRGB\"  view \"Standard\" }\n");
  job.mode = JobMode::check;
  const JobResult r = run_job(job);
  EXPECT_EQ(text(r), "");
  EXPECT_EQ(r.status, JobStatus::ok);
  EXPECT_FALSE(r.rendered);
  EXPECT_TRUE(r.outputs.empty());
  EXPECT_FALSE(fs::exists(d / "o.png"));
}

// check and deps make no meshes; the summary still counts the triangles the render draws
// (icosphere 1: 80; cylinder 8: a band of 16 and two caps of 8), from the load's budget.
TEST(RunJob, SummaryCountsTrianglesWithoutMeshes) {
  const fs::path d = scratch("summary");
  for (const JobMode mode : {JobMode::check, JobMode::deps, JobMode::render}) {
    Job job = tiny_job(d, "object c { cylinder 8  material { diffuse [1 1 1] } }\n");
    job.mode = mode;
    job.outputs = {(d / "s.png").string()};
    const JobResult r = run_job(job);
    EXPECT_EQ(text(r), "");
    EXPECT_EQ(r.scene.objects, 2u);
    EXPECT_EQ(r.scene.triangles, 112u) << int(mode);
    if (mode == JobMode::render) {
      EXPECT_EQ(r.stats.triangles, 112u);
    }
  }
}

// The output block's file is written relative to the scene file.
TEST(RunJob, OutputBlockFileRelativeToTheScene) {
  const fs::path d = scratch("block");
  const Job job = tiny_job(d, "output { file \"sub/o.png\" }\n");
  fs::create_directories(d / "sub");
  const JobResult r = run_job(job);
  EXPECT_EQ(text(r), "");
  ASSERT_EQ(r.outputs.size(), 1u);
  EXPECT_EQ(r.outputs[0].path, (d / "sub" / "o.png").string());
  EXPECT_TRUE(fs::exists(d / "sub" / "o.png"));
}

TEST(WarningsAsErrors, TurnsEveryWarningIntoAnError) {
  Diagnostics d;
  d.warning({0, 1, 1, 1}, "parameter \"k\" is never used", "remove it");
  d.note({0, 2, 1, 1}, "defined here");
  d.error({0, 3, 1, 1}, "bad");
  const Diagnostics e = warnings_as_errors(d);
  ASSERT_EQ(e.items().size(), 3u);
  EXPECT_EQ(e.error_count(), 2u);
  EXPECT_EQ(e.items()[0].severity, Severity::error);
  EXPECT_EQ(e.items()[0].message, "parameter \"k\" is never used [--werror]");
  EXPECT_EQ(e.items()[0].hint, "remove it");
  EXPECT_EQ(e.items()[1].severity, Severity::note);
  EXPECT_EQ(e.items()[2].message, "bad");
  Diagnostics clean;
  clean.note(kNoLoc, "fyi");
  EXPECT_FALSE(warnings_as_errors(clean).has_errors());
}

}  // namespace
}  // namespace glint::batch
