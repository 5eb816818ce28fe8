// run_sweep on a small lit sphere: which frames re-shade, that every frame equals a plain
// render with the same --set, the manifests and the sheet, resuming, and the errors that
// stop a sweep before it renders.
#include "glint/batch/sweep_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "glint/batch/job.h"
#include "glint/io/image_writer.h"

namespace fs = std::filesystem;

namespace glint::batch {
namespace {

const char* kBall = R"(glint 1
image  { size 48 32  background [0.05 0.05 0.08] }
camera { position [0 0 4]  look_at [0 0 0]  fov 45deg }
param shininess = 32
param exponent = 10
param offset = 0
param mode = phong
light key spot { position [2 3 4]  direction [-2 -3 -4]  diffuse [1 1 1]  specular [1 1 1]
                 cutoff 40deg  exponent $exponent }
material plastic { ambient [0.1 0.5 0.8]  diffuse [0.1 0.5 0.8]  specular [1 1 1]
                   shininess $shininess }
object ball { icosphere 2  material plastic  shading $mode  translate [$offset 0 0] }
)";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(GLINT_BINARY_DIR) / "sweep_test" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  std::ofstream(p / "ball.glint") << kBall;
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string text(const SweepResult& r) {
  return format_diagnostics(r.diagnostics, r.sources);
}

SweepJob ball_job(const fs::path& d, std::vector<std::string> params) {
  SweepJob job;
  job.scene_path = (d / "ball.glint").string();
  job.param_flags = std::move(params);
  job.pattern = (d / "out" / "f_{#}.png").string();
  return job;
}

// The image `glint render --set ...` writes for the same values.
FloatImage plain_render(const fs::path& d, const std::vector<scene::ParamOverride>& sets,
                        const std::string& name) {
  Job job;
  job.scene_path = (d / "ball.glint").string();
  job.overrides = sets;
  job.outputs = {(d / name).string()};
  JobResult r = run_job(job);
  EXPECT_EQ(r.status, JobStatus::ok) << format_diagnostics(r.diagnostics, r.sources);
  return io::read_image((d / name).string());
}

void expect_same_pixels(const FloatImage& a, const FloatImage& b, const std::string& what) {
  ASSERT_EQ(a.width, b.width) << what;
  ASSERT_EQ(a.height, b.height) << what;
  ASSERT_EQ(a.pixels.size(), b.pixels.size()) << what;
  size_t differ = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) differ += a.pixels[i] != b.pixels[i];
  EXPECT_EQ(differ, 0u) << what;
}

TEST(RunSweep, ShadingSweepReshadesAndEqualsPlainRenders) {
  const fs::path d = scratch("shading");
  SweepJob job = ball_job(d, {"shininess=1,8,64"});
  job.sheet = (d / "out" / "sheet.png").string();
  job.manifests = {(d / "out" / "m.csv").string(), (d / "out" / "m.json").string()};
  const SweepResult r = run_sweep(job);
  ASSERT_EQ(r.status, JobStatus::ok) << text(r);
  EXPECT_EQ(text(r), "");
  ASSERT_EQ(r.frame_results.size(), 3u);
  EXPECT_EQ(r.frame_results[0].path, FramePath::rendered);
  EXPECT_EQ(r.frame_results[0].why_rendered, "the base frame");
  EXPECT_EQ(r.frame_results[1].path, FramePath::reshaded);
  EXPECT_EQ(r.frame_results[2].path, FramePath::reshaded);
  const char* values[] = {"1", "8", "64"};
  for (int i = 0; i < 3; ++i) {
    const SweepFrameResult& f = r.frame_results[size_t(i)];
    EXPECT_EQ(f.file, (d / "out" / ("f_" + std::to_string(i) + ".png")).string());
    EXPECT_EQ(f.status, OutputStatus::written);
    expect_same_pixels(io::read_image(f.file),
                       plain_render(d, {{"shininess", values[i]}}, "plain.png"), f.file);
  }
  // The manifests name every frame with its exact value.
  const std::string out = (d / "out").string();
  EXPECT_EQ(slurp(d / "out" / "m.csv"), "index,file,shininess\n0," + out + "/f_0.png,1\n1," + out +
                                            "/f_1.png,8\n2," + out + "/f_2.png,64\n");
  EXPECT_NE(slurp(d / "out" / "m.json")
                .find("{\"index\": 2, \"file\": \"" + out +
                      "/f_2.png\", \"values\": "
                      "{\"shininess\": 64}}"),
            std::string::npos);
  // The sheet: 2 columns (ceil(sqrt(3))), frame 0 at the padding corner, bit for bit.
  ASSERT_EQ(r.extras.size(), 3u);
  EXPECT_EQ(r.extras[0].status, OutputStatus::written);
  const FloatImage sheet = io::read_image(job.sheet);
  const FloatImage f0 = io::read_image(r.frame_results[0].file);
  EXPECT_GE(sheet.width, 4 + 2 * (48 + 4));
  for (int y = 0; y < f0.height; ++y) {
    for (int x = 0; x < f0.width; ++x) {
      for (int c = 0; c < 3; ++c) ASSERT_EQ(sheet.pixel(4 + x, 4 + y)[c], f0.pixel(x, y)[c]);
    }
  }
}

TEST(RunSweep, ShadingModelsReshadeToo) {
  const fs::path d = scratch("models");
  const SweepResult r = run_sweep(ball_job(d, {"mode=flat,gouraud,phong,blinn_phong"}));
  ASSERT_EQ(r.status, JobStatus::ok) << text(r);
  const char* models[] = {"flat", "gouraud", "phong", "blinn_phong"};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.frame_results[i].path, i == 0 ? FramePath::rendered : FramePath::reshaded);
    expect_same_pixels(io::read_image(r.frame_results[i].file),
                       plain_render(d, {{"mode", models[i]}}, "plain.png"), models[i]);
  }
}

TEST(RunSweep, TwoFramesAtOnceAtAnyPngLevelGiveThePlainRendersPixels) {
  // The re-shade path a sweep takes frame after frame: two workers each re-shading into its
  // own reused image from the base frame's kept weights, PNG at the sweep's level 1 and at 9.
  const fs::path d = scratch("levels");
  SweepJob fast = ball_job(d, {"shininess=2,5,11,23,47,96", "exponent=1,30"});
  fast.jobs = 2;
  fast.threads = 2;
  EXPECT_EQ(fast.png_compression, 1);
  SweepJob small = fast;
  small.png_compression = 9;
  small.pattern = (d / "out9" / "f_{#}.png").string();
  const SweepResult a = run_sweep(fast);
  const SweepResult b = run_sweep(small);
  ASSERT_EQ(a.status, JobStatus::ok) << text(a);
  ASSERT_EQ(b.status, JobStatus::ok) << text(b);
  ASSERT_EQ(a.frames.size(), 12u);
  uintmax_t bytes_fast = 0, bytes_small = 0;
  for (size_t i = 0; i < a.frames.size(); ++i) {
    EXPECT_EQ(a.frame_results[i].path, i == 0 ? FramePath::rendered : FramePath::reshaded);
    const FloatImage fa = io::read_image(a.frame_results[i].file);
    expect_same_pixels(fa, io::read_image(b.frame_results[i].file),
                       "level 9, frame " + std::to_string(i));
    bytes_fast += fs::file_size(a.frame_results[i].file);
    bytes_small += fs::file_size(b.frame_results[i].file);
  }
  EXPECT_GT(bytes_fast, bytes_small);
  const char* shininess[] = {"2", "5", "11", "23", "47", "96"};
  for (size_t i : {size_t(0), size_t(3), size_t(7), size_t(11)}) {
    expect_same_pixels(
        io::read_image(a.frame_results[i].file),
        plain_render(d, {{"shininess", shininess[i / 2]}, {"exponent", i % 2 ? "30" : "1"}},
                     "plain.png"),
        a.frame_results[i].file);
  }
}

TEST(RunSweep, GeometrySweepRendersEveryFrameFullyAndSaysWhy) {
  const fs::path d = scratch("geometry");
  const SweepResult r = run_sweep(ball_job(d, {"offset=-0.5,0.5", "shininess=2,64"}));
  ASSERT_EQ(r.status, JobStatus::ok) << text(r);
  ASSERT_EQ(r.frame_results.size(), 4u);
  EXPECT_EQ(r.frame_results[1].path, FramePath::reshaded);  // same offset as frame 0
  EXPECT_EQ(r.frame_results[2].path, FramePath::rendered);
  EXPECT_EQ(r.frame_results[2].why_rendered, "the geometry of object \"ball\" changed");
  EXPECT_EQ(r.frame_results[3].path, FramePath::rendered);
  expect_same_pixels(io::read_image(r.frame_results[3].file),
                     plain_render(d, {{"offset", "0.5"}, {"shininess", "64"}}, "plain.png"),
                     "frame 3");
}

TEST(RunSweep, ImagesDoNotDependOnJobsOrReshading) {
  const fs::path d = scratch("paths");
  SweepJob a = ball_job(d, {"shininess=1:100:4", "exponent=0,30"});
  a.pattern = (d / "a" / "{shininess}_{exponent}.png").string();
  SweepJob b = a;
  b.pattern = (d / "b" / "{shininess}_{exponent}.png").string();
  b.reshade = false;
  b.jobs = 3;
  const SweepResult ra = run_sweep(a);
  const SweepResult rb = run_sweep(b);
  ASSERT_EQ(ra.status, JobStatus::ok) << text(ra);
  ASSERT_EQ(rb.status, JobStatus::ok) << text(rb);
  ASSERT_EQ(ra.frame_results.size(), 8u);
  EXPECT_EQ(ra.frame_results[1].file, (d / "a" / "1_30.png").string());
  EXPECT_EQ(ra.frame_results[2].file, (d / "a" / "34_0.png").string());
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(ra.frame_results[i].path, i == 0 ? FramePath::rendered : FramePath::reshaded);
    EXPECT_EQ(rb.frame_results[i].path, FramePath::rendered);
    EXPECT_EQ(rb.frame_results[i].why_rendered, i == 0 ? "the base frame" : "re-shading is off");
    expect_same_pixels(io::read_image(ra.frame_results[i].file),
                       io::read_image(rb.frame_results[i].file), ra.frame_results[i].file);
  }
}

TEST(RunSweep, RerunResumesAndForceRendersAgain) {
  const fs::path d = scratch("resume");
  SweepJob job = ball_job(d, {"shininess=1,8,64"});
  job.sheet = (d / "out" / "sheet.png").string();
  ASSERT_EQ(run_sweep(job).status, JobStatus::ok);
  const std::string sheet_before = slurp(job.sheet);
  fs::remove(d / "out" / "f_1.png");  // as if the first run had been killed there
  const SweepResult again = run_sweep(job);
  ASSERT_EQ(again.status, JobStatus::ok) << text(again);
  EXPECT_EQ(again.frame_results[0].path, FramePath::up_to_date);
  EXPECT_EQ(again.frame_results[1].path, FramePath::reshaded);
  EXPECT_EQ(again.frame_results[2].path, FramePath::up_to_date);
  EXPECT_EQ(slurp(job.sheet), sheet_before);  // up-to-date frames read back for the sheet
  job.force = true;
  const SweepResult forced = run_sweep(job);
  EXPECT_EQ(forced.frame_results[0].path, FramePath::rendered);
  EXPECT_EQ(forced.frame_results[2].path, FramePath::reshaded);
  // A different value of a frame is a different input: not up to date.
  job.force = false;
  job.param_flags = {"shininess=1,9,64"};
  const SweepResult changed = run_sweep(job);
  EXPECT_EQ(changed.frame_results[0].path, FramePath::up_to_date);
  EXPECT_EQ(changed.frame_results[1].path, FramePath::reshaded);
}

TEST(RunSweep, MistakesStopTheSweepBeforeRendering) {
  const fs::path d = scratch("mistakes");
  SweepJob unknown = ball_job(d, {"shinyness=1,2"});
  SweepResult r = run_sweep(unknown);
  EXPECT_EQ(r.status, JobStatus::scene_error);
  EXPECT_TRUE(r.frame_results.empty());
  EXPECT_EQ(text(r),
            "<--param>:1:1: error: --param names no parameter \"shinyness\"\n"
            "    1 | shinyness=1,2\n"
            "      | ^~~~~~~~~\n"
            "hint: did you mean \"shininess\"?\n");

  SweepJob both = ball_job(d, {"shininess=1,2"});
  both.overrides = {{"shininess", "3"}};
  r = run_sweep(both);
  EXPECT_EQ(r.status, JobStatus::scene_error);
  EXPECT_EQ(r.diagnostics.items().at(0).message,
            "parameter \"shininess\" is swept and set with --set");

  SweepJob same = ball_job(d, {"shininess=1,2"});
  same.pattern = (d / "same.png").string();
  r = run_sweep(same);
  EXPECT_EQ(r.status, JobStatus::scene_error);
  EXPECT_EQ(r.diagnostics.items().at(0).message,
            "frames 0 and 1 would both write \"" + (d / "same.png").string() + "\"");
  EXPECT_FALSE(fs::exists(d / "same.png"));

  SweepJob manifest = ball_job(d, {"shininess=1,2"});
  manifest.manifests = {(d / "m.txt").string()};
  r = run_sweep(manifest);
  EXPECT_EQ(r.diagnostics.items().at(0).message,
            "--manifest \"" + (d / "m.txt").string() + "\": a manifest is .csv or .json");

  // A value the scene rejects fails its frame only.
  SweepJob negative = ball_job(d, {"shininess=4,-1,8"});
  r = run_sweep(negative);
  EXPECT_EQ(r.status, JobStatus::scene_error);
  ASSERT_EQ(r.frame_results.size(), 3u);
  EXPECT_EQ(r.frame_results[0].status, OutputStatus::written);
  EXPECT_EQ(r.frame_results[1].path, FramePath::failed);
  EXPECT_EQ(r.frame_results[2].status, OutputStatus::written);
  EXPECT_FALSE(fs::exists(d / "out" / "f_1.png"));
}

TEST(RunSweep, DefaultPatternFollowsTheOutputBlock) {
  const fs::path d = scratch("default");
  std::ofstream(d / "ball.glint") << kBall << "output { file \"img/shiny.png\" }\n";
  SweepJob job = ball_job(d, {"shininess=1,2"});
  job.pattern.clear();
  const SweepResult r = run_sweep(job);
  ASSERT_EQ(r.status, JobStatus::ok) << text(r);
  EXPECT_EQ(r.frame_results[1].file, (d / "img" / "shiny_1.png").string());
  EXPECT_TRUE(fs::exists(d / "img" / "shiny_1.png"));
}

}  // namespace
}  // namespace glint::batch
