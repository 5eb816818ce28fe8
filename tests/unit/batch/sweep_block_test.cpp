// A scene's sweep block through batch/: sweep_block_params reads each VALUES at its place in
// the scene (escapes counted as written), check_sweep_block reports what glint check adds to
// the builder's checks, and run_sweep takes the parameters, zip, pattern, sheet and manifests
// from the block where the job's flags leave them out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "glint/batch/sweep.h"
#include "glint/batch/sweep_run.h"
#include "glint/scene/load.h"

namespace fs = std::filesystem;

namespace glint::batch {
namespace {

const std::string kHead = R"(glint 1
image { size 16 12 }
camera { position [0 0 3] }
param shininess = 32
param tint = [1 1 1]
param model = phong
light l point { position [0 2 5] }
object o { icosphere 1  shading $model  material { diffuse $tint  shininess $shininess } }
)";

// The scene `kHead + block`, built; its diagnostics so far in `diags`.
std::optional<Scene> load(const std::string& block, SourceManager& sources, Diagnostics& diags) {
  return scene::load_scene_text("s.glint", kHead + block, {}, sources, diags);
}

TEST(SweepBlock, ValuesAreReadWhereTheSceneSpellsThem) {
  SourceManager sources;
  Diagnostics diags;
  const std::optional<Scene> s =
      load("sweep {\n  param model \"\\\"a b\\\",phong\"\n  param shininess \"1:8:log4\"\n}\n",
           sources, diags);
  ASSERT_TRUE(s) << format_diagnostics(diags, sources);
  ASSERT_TRUE(s->sweep);
  const std::optional<std::vector<SweepParam>> params = sweep_block_params(*s->sweep, diags);
  ASSERT_TRUE(params) << format_diagnostics(diags, sources);
  ASSERT_EQ(params->size(), 2u);
  EXPECT_EQ((*params)[0].name, "model");
  ASSERT_EQ((*params)[0].values.size(), 2u);
  EXPECT_EQ((*params)[0].values[0].label, "a b");
  // `phong` is bytes 6-10 of the text and, after two two-byte escapes, columns 24-28 of
  // line 10 as written.
  EXPECT_EQ((*params)[0].values[1].loc.line, 10u);
  EXPECT_EQ((*params)[0].values[1].loc.column, 24u);
  EXPECT_EQ((*params)[0].values[1].loc.length, 5u);
  std::vector<std::string> texts;
  for (const SweepValue& v : (*params)[1].values) texts.push_back(v.text);
  EXPECT_EQ(texts, (std::vector<std::string>{"1", "2", "4", "8"}));

  Diagnostics bad;
  const std::optional<Scene> b =
      load("sweep { param shininess \"\\\"x\\\",1:2:0\" }\n", sources, bad);
  ASSERT_TRUE(b) << format_diagnostics(bad, sources);
  EXPECT_FALSE(sweep_block_params(*b->sweep, bad));
  EXPECT_EQ(format_diagnostics(bad, sources),
            "s.glint:9:36: error: a range needs at least 2 values, not 0\n"
            "    9 | sweep { param shininess \"\\\"x\\\",1:2:0\" }\n"
            "      |                                    ^\n"
            "hint: list a single value as it is: 32\n");

  // A VALUES string has its own escapes inside the scene's string: the caret spans `\\b`
  // as the file spells it.
  Diagnostics escape;
  const std::optional<Scene> e =
      load("sweep { param model \"\\\"a\\\\b\\\"\" }\n", sources, escape);
  ASSERT_TRUE(e) << format_diagnostics(escape, sources);
  EXPECT_FALSE(sweep_block_params(*e->sweep, escape));
  EXPECT_EQ(format_diagnostics(escape, sources),
            "s.glint:9:25: error: unknown escape \"\\b\"\n"
            "    9 | sweep { param model \"\\\"a\\\\b\\\"\" }\n"
            "      |                         ^~~\n"
            "hint: the escapes are \\\", \\\\, \\n and \\t\n");
}

TEST(SweepBlock, CheckReportsZipCountsSetAndThePattern) {
  SourceManager sources;
  Diagnostics diags;
  std::optional<Scene> s =
      load("sweep {\n  zip on\n  param shininess \"1,2,3\"\n  param tint \"[1 0 0],[0 1 0]\"\n}\n",
           sources, diags);
  ASSERT_TRUE(s);
  EXPECT_FALSE(check_sweep_block(*s, {}, diags));
  EXPECT_EQ(format_diagnostics(diags, sources),
            "s.glint:12:9: error: a zip pairs equal numbers of values, but \"shininess\" has 3 "
            "and \"tint\" has 2\n"
            "   12 |   param tint \"[1 0 0],[0 1 0]\"\n"
            "      |         ^~~~\n"
            "hint: give every parameter the same count, or sweep a grid (without --zip)\n");

  Diagnostics set;
  s = load("sweep { param shininess \"1,2\"  file \"f_{#}.png\" }\n", sources, set);
  ASSERT_TRUE(s);
  EXPECT_TRUE(check_sweep_block(*s, {{"tint", "[1 0 0]"}}, set));
  EXPECT_FALSE(check_sweep_block(*s, {{"shininess", "4"}}, set));
  ASSERT_EQ(set.items().size(), 1u);
  EXPECT_EQ(set.items()[0].message, "parameter \"shininess\" is swept and set with --set");

  Diagnostics names;
  s = load("sweep { param model \"a,\\\"..\\\"\"  file \"out/{model}/f.png\" }\n", sources, names);
  ASSERT_TRUE(s);
  EXPECT_FALSE(check_sweep_block(*s, {}, names));
  ASSERT_EQ(names.items().size(), 1u);
  EXPECT_EQ(names.items()[0].message,
            "value \"..\" of \"model\" cannot go into a file name: it names a folder");
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(SweepBlock, RunSweepTakesWhatTheJobLeavesOutFromTheBlock) {
  const fs::path d = fs::path(GLINT_BINARY_DIR) / "sweep_block_test" / "run";
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "s.glint") << kHead
                               << "sweep {\n  zip on\n  param shininess \"4,16\"\n"
                                  "  param tint \"[1 0 0],[0 1 0]\"\n"
                                  "  file \"out/{shininess}.png\"\n  manifest \"out/m.csv\"\n}\n";
  SweepJob job;
  job.scene_path = (d / "s.glint").string();
  SweepResult r = run_sweep(job);
  ASSERT_EQ(r.status, JobStatus::ok) << format_diagnostics(r.diagnostics, r.sources);
  EXPECT_EQ(r.mode, SweepMode::zip);
  ASSERT_EQ(r.frame_results.size(), 2u);
  EXPECT_EQ(r.frame_results[1].file, (d / "out/16.png").string());
  EXPECT_EQ(slurp(d / "out/m.csv"), "index,file,shininess,tint\n0," + (d / "out/4.png").string() +
                                        ",4,[1 0 0]\n1," + (d / "out/16.png").string() +
                                        ",16,[0 1 0]\n");
  // --param replaces the params and the zip: a grid of one parameter, into the block's file.
  job.param_flags = {"shininess=2,8,32"};
  r = run_sweep(job);
  ASSERT_EQ(r.status, JobStatus::ok) << format_diagnostics(r.diagnostics, r.sources);
  EXPECT_EQ(r.mode, SweepMode::grid);
  EXPECT_EQ(r.frame_results.size(), 3u);
  EXPECT_EQ(r.frame_results[2].file, (d / "out/32.png").string());
  // Under output_dir: the block's paths relative to the scene's folder.
  job.param_flags.clear();
  job.output_dir = (d / "into").string();
  r = run_sweep(job);
  ASSERT_EQ(r.status, JobStatus::ok) << format_diagnostics(r.diagnostics, r.sources);
  EXPECT_EQ(r.frame_results[0].file, (d / "into/out/4.png").string());
  EXPECT_TRUE(fs::exists(d / "into/out/m.csv"));
}

}  // namespace
}  // namespace glint::batch
