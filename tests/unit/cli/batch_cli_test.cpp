// glint batch, deps and several-scene render as a user runs them: mirrored outputs, the
// include rule, up to date and --force, the summary and report, -j and GNU parallel shards
// equal to single runs pixel for pixel, and a SIGTERM mid-batch that leaves no temporary or
// partial file and resumes.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "glint/io/image_writer.h"

namespace fs = std::filesystem;

namespace glint {
namespace {

struct Outcome {
  int code = -1;
  std::string out, err;
};

const fs::path& root() {
  static const fs::path p = fs::path(GLINT_BINARY_DIR) / "batch_cli_test";
  return p;
}

fs::path scratch(const std::string& name) {
  const fs::path p = root() / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// Runs `command` (shell syntax) in `dir`, without $OCIO or Slurm's array variables.
Outcome sh(const fs::path& dir, const std::string& command) {
  static int n = 0;
  const std::string id = std::to_string(getpid()) + "-" + std::to_string(n++);
  const fs::path out = root() / ("out" + id + ".txt");
  const fs::path err = root() / ("err" + id + ".txt");
  const std::string cmd =
      "cd '" + dir.string() +
      "' && unset OCIO SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_COUNT SLURM_ARRAY_TASK_MIN "
      "SLURM_ARRAY_TASK_STEP; { " +
      command + " ; } >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  Outcome r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

Outcome glint(const fs::path& dir, const std::string& args) {
  fs::create_directories(root());
  return sh(dir, std::string("'") + GLINT_EXE + "' " + args);
}

// A small scene whose light sits at `x`, with a parameter g.
std::string scene(int x, int size = 32) {
  return "glint 1\nparam g = 0.5\nimage { size " + std::to_string(size) + " " +
         std::to_string(size) + " }\ncamera { position [0 0 3] }\nlight l point { position [" +
         std::to_string(x) +
         " 1 5] }\nobject o { icosphere 2  material { diffuse [$g 0.5 0.5] } }\n";
}

// Every image file under `dir`, relative.
std::set<std::string> images_under(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".png" || ext == ".exr") out.insert(e.path().lexically_relative(dir).string());
  }
  return out;
}

std::set<std::string> temp_files_under(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp-") != std::string::npos) {
      out.insert(e.path().string());
    }
  }
  return out;
}

// The same images, pixel for pixel, under both folders.
void expect_same_images(const fs::path& a, const fs::path& b) {
  const std::set<std::string> names = images_under(a);
  EXPECT_EQ(names, images_under(b));
  for (const std::string& n : names) {
    EXPECT_EQ(io::read_image((a / n).string()).pixels, io::read_image((b / n).string()).pixels)
        << n;
  }
}

// sc/a.glint, sc/sub/b.glint (includes sc/sub/light.glint), sc/include/common.glint.
fs::path make_scenes(const std::string& name) {
  const fs::path d = scratch(name);
  write(d / "sc/a.glint", scene(0));
  write(d / "sc/sub/light.glint", "glint 1\nlight extra point { position [2 2 2] }\n");
  write(d / "sc/sub/b.glint", scene(1) + "include \"light.glint\"\n");
  write(d / "sc/include/common.glint", "glint 1\nparam unused = 1\n");
  return d;
}

TEST(CliRender, SeveralScenesAndFlagsOnEitherSide) {
  const fs::path d = make_scenes("several");
  fs::create_directories(d / "out");
  fs::create_directories(d / "out2");
  const Outcome r = glint(d, "render sc/a.glint --set g=0.25 -o out/ sc/sub/b.glint -o out2/ -q");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "");
  for (const char* file : {"out/a.png", "out2/a.png", "out/b.png", "out2/b.png"}) {
    const io::ImageFileInfo info = io::read_image_info((d / file).string());
    bool found = false;
    for (const auto& [k, v] : info.metadata) found |= k == "glint:params" && v == "g=0.25";
    EXPECT_TRUE(found) << file;
  }
}

TEST(CliRender, SeveralScenesNeedDirectoryOutputs) {
  const fs::path d = make_scenes("several_file");
  const Outcome r = glint(d, "render sc/a.glint sc/sub/b.glint -o x.png");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "glint: error: -o x.png names one file, and 2 scenes are rendered\n"
            "hint: give a directory (ending in '/') or render one scene at a time\n");
}

TEST(CliDeps, ListsSceneIncludesOnePerLine) {
  const fs::path d = make_scenes("deps");
  const Outcome r = glint(d, "deps sc/sub/b.glint");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "sc/sub/b.glint\nsc/sub/light.glint\n");
  EXPECT_EQ(glint(d, "deps sc/missing.glint").code, 2);
}

TEST(CliBatch, MirrorsSkipsIncludesThenUpToDateAndForce) {
  const fs::path d = make_scenes("mirror");
  Outcome r = glint(d, "batch sc -o out --report out/report.json");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out,
            "wrote out/a.png\nwrote out/sub/b.png\nbatch: 2 rendered, 0 up to date, 0 failed\n");
  EXPECT_EQ(r.err, "[1/2] sc/a.glint: rendered\n[2/2] sc/sub/b.glint: rendered\n");
  const nlohmann::json report = nlohmann::json::parse(slurp(d / "out/report.json"));
  ASSERT_EQ(report["jobs"].size(), 2u);
  EXPECT_EQ(report["jobs"][1]["scene"], "sc/sub/b.glint");
  EXPECT_EQ(report["jobs"][1]["status"], "rendered");
  EXPECT_EQ(report["jobs"][1]["outputs"][0], "out/sub/b.png");
  EXPECT_EQ(report["jobs"][1]["parameters"]["g"], "0.5");
  EXPECT_EQ(report["jobs"][1]["triangles"], 320);
  EXPECT_EQ(report["rendered"], 2);

  r = glint(d, "batch sc -o out");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "batch: 0 rendered, 2 up to date, 0 failed\n");
  write(d / "sc/sub/light.glint", "glint 1\nlight extra point { position [2 2 3] }\n");
  r = glint(d, "batch sc -o out");  // an include changed: only b renders
  EXPECT_EQ(r.out, "wrote out/sub/b.png\nbatch: 1 rendered, 1 up to date, 0 failed\n");
  r = glint(d, "batch sc -o out --set g=0.5");  // the same resolved value: up to date
  EXPECT_EQ(r.out, "batch: 0 rendered, 2 up to date, 0 failed\n");
  r = glint(d, "batch sc -o out --force -q");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out + r.err, "");
}

TEST(CliBatch, FailuresDoNotStopItAndExitOne) {
  const fs::path d = make_scenes("fail");
  write(d / "sc/bad.glint", "glint 1\ncmera { position [0 0 3] }\n");
  const Outcome r = glint(d, "batch sc -o out --report r.json");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out,
            "wrote out/a.png\nwrote out/sub/b.png\nbatch: 2 rendered, 0 up to date, 1 failed\n"
            "failed: sc/bad.glint: sc/bad.glint:2:1: error: unknown key \"cmera\" at top "
            "level\n");
  EXPECT_NE(r.err.find("[2/3] sc/bad.glint: failed\n"), std::string::npos) << r.err;
  const nlohmann::json report = nlohmann::json::parse(slurp(d / "r.json"));
  EXPECT_EQ(report["jobs"][1]["status"], "failed");
  EXPECT_EQ(report["jobs"][1]["error"],
            "sc/bad.glint:2:1: error: unknown key \"cmera\" at top level");
  EXPECT_EQ(report["failed"], 1);
}

// `count` scenes: sc/sNN.glint (even N) and sc/deep/tNN.glint (odd N).
fs::path make_many(const std::string& name, int count, int size) {
  const fs::path d = scratch(name);
  for (int i = 0; i < count; ++i) {
    const std::string file = fmt::format("{}{:02}.glint", i % 2 ? "sc/deep/t" : "sc/s", i);
    write(d / file, scene(i - count / 2, size));
  }
  return d;
}

TEST(CliBatch, ConcurrentJobsEqualSingleRenders) {
  const fs::path d = make_many("concurrent", 6, 48);
  const Outcome r = glint(d, "batch sc -o out -j 3 --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  // The same scenes one process each, default threads.
  for (const std::string& n : images_under(d / "out")) {
    const fs::path scene_file = (d / "sc" / n).replace_extension(".glint");
    const fs::path dir = (d / "single" / n).parent_path();
    fs::create_directories(dir);
    ASSERT_EQ(glint(d, "render -q " + scene_file.string() + " -o " + dir.string() + "/").code, 0);
  }
  EXPECT_EQ(images_under(d / "out").size(), 6u);
  expect_same_images(d / "out", d / "single");
}

TEST(CliBatch, GnuParallelShardsEqualOneProcess) {
  if (sh(root(), "command -v parallel").code != 0) {
    GTEST_SKIP() << "GNU parallel is not installed (scripts/install-deps.sh installs it)";
  }
  const fs::path d = make_many("shards", 7, 32);
  ASSERT_EQ(glint(d, "batch sc -o whole -q").code, 0);
  const Outcome r = sh(d, std::string("parallel -j 3 ") + GLINT_EXE +
                              " batch sc -o sharded --shard {}/3 -q ::: 1 2 3");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_images(d / "whole", d / "sharded");
  // Each shard rendered its own jobs only: a second shard run finds its part up to date.
  EXPECT_EQ(glint(d, "batch sc -o sharded --shard 2/3").out,
            "batch: 0 rendered, 2 up to date, 0 failed, shard 2/3 of 7 scenes\n");
}

TEST(CliBatch, SlurmArrayVariablesPickTheShard) {
  const fs::path d = make_many("slurm_env", 4, 16);
  const Outcome r = sh(d, std::string("SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2 ") +
                              GLINT_EXE + " batch sc -o out");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out,
            "wrote out/deep/t03.png\nwrote out/s02.png\n"
            "batch: 2 rendered, 0 up to date, 0 failed, shard 2/2 of 4 scenes\n");
}

// Starts glint with `args` in `dir`, stdout on a pipe; returns the pid and the read end.
pid_t spawn(const fs::path& dir, const std::vector<std::string>& args, int& out_fd) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 1);
    close(fds[0]);
    close(fds[1]);
    if (chdir(dir.c_str()) != 0) _exit(127);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(GLINT_EXE));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(GLINT_EXE, argv.data());
    _exit(127);
  }
  close(fds[1]);
  out_fd = fds[0];
  return pid;
}

// Reads until a "wrote " line has arrived.
bool wait_for_wrote(int fd) {
  std::string seen;
  char buf[256];
  for (;;) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n <= 0) return false;
    seen.append(buf, size_t(n));
    if (seen.find("wrote ") != std::string::npos && seen.find('\n') != std::string::npos) {
      return true;
    }
  }
}

void interrupted_batch_resumes(int sig, int expected_code, const std::string& name) {
  // Scenes big enough that the batch is still rendering when the signal comes.
  const fs::path d = make_many(name, 6, 512);
  ASSERT_EQ(glint(d, "batch sc -o whole -q").code, 0);
  int fd = -1;
  const pid_t pid = spawn(d, {"batch", "sc", "-o", "out", "--threads", "1"}, fd);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for_wrote(fd));
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  close(fd);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), expected_code);
  EXPECT_EQ(temp_files_under(d / "out"), std::set<std::string>{});
  // What is there is complete: every image equals the uninterrupted one.
  const std::set<std::string> done = images_under(d / "out");
  EXPECT_GE(done.size(), 1u);
  EXPECT_LT(done.size(), 6u) << "the batch finished before the signal: nothing was tested";
  for (const std::string& n : done) {
    EXPECT_EQ(io::read_image((d / "out" / n).string()).pixels,
              io::read_image((d / "whole" / n).string()).pixels)
        << n;
  }
  const Outcome again = glint(d, "batch sc -o out");
  EXPECT_EQ(again.code, 0);
  EXPECT_NE(again.out.find("batch: " + std::to_string(6 - done.size()) + " rendered, " +
                           std::to_string(done.size()) + " up to date, 0 failed"),
            std::string::npos)
      << again.out;
  expect_same_images(d / "whole", d / "out");
}

TEST(CliBatch, SigtermLeavesNoPartialFileExits143AndResumes) {
  interrupted_batch_resumes(SIGTERM, 143, "sigterm");
}

TEST(CliBatch, SigintExits130) {
  interrupted_batch_resumes(SIGINT, 130, "sigint");
}

TEST(CliBatch, StaleTempFileOfAKilledRunIsRemoved) {
  const fs::path d = make_scenes("stale");
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // a PID that is no process now
  const fs::path stale = d / "out" / (".a.tmp-" + std::to_string(child) + "-0.png");
  const fs::path other = d / "out" / "notes.tmp-1-0.png";  // not glint's pattern: kept
  write(stale, "partial");
  write(other, "kept");
  ASSERT_EQ(glint(d, "batch sc -o out -q").code, 0);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(other));
}

}  // namespace
}  // namespace glint
