// Writes that fail: a full disk (write() failing with EFBIG under RLIMIT_FSIZE) is a glint
// error for every format, never a process exit or a truncated file, and leaves no temporary
// file; a destination that is a symbolic link is refused and left as it was.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "glint/io/image_writer.h"

namespace fs = std::filesystem;
using namespace glint::io;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(GLINT_BINARY_DIR) / "write_faults_test" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Outcome {
  bool exited = false;
  int code = -1;
  std::string err;
};

// Largest file the child may write: far below every encoded image of kScene (the smallest,
// the JPEG, is about 13 KB), above nothing glint needs to write.
constexpr rlim_t kFileSizeLimit = 512;
// A child still running after this long is killed (SIGALRM): a hang fails, it does not block.
constexpr unsigned kChildSeconds = 60;

// Runs glint with `args` in a child whose files may not grow past kFileSizeLimit bytes, with
// SIGXFSZ ignored so that write() fails with EFBIG as on a full disk; stderr captured.
Outcome glint_with_small_files(const std::vector<std::string>& args, const fs::path& err_file) {
  const pid_t pid = fork();
  if (pid == 0) {
    // stderr's file is subject to the limit too; glint's one error line fits well below it.
    const int fd = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(null, 1);
    const rlimit limit{kFileSizeLimit, kFileSizeLimit};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    ::signal(SIGXFSZ, SIG_IGN);
    ::alarm(kChildSeconds);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(GLINT_EXE));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(GLINT_EXE, argv.data());
    _exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  Outcome r;
  r.exited = WIFEXITED(status);
  r.code = r.exited ? WEXITSTATUS(status) : -1;
  r.err = slurp(err_file);
  return r;
}

const char* kScene = R"(glint 1
image { size 256 256 }
camera { position [0 0 3] }
light l point { position [2 3 5] }
object o { icosphere 3  material { diffuse [0.5 0.3 0.2] specular [1 1 1] shininess 20 } }
)";

TEST(WriteFaults, AFullDiskIsAGlintErrorForEveryFormat) {
  const fs::path d = scratch("full_disk");
  std::ofstream(d / "s.glint") << kScene;
  for (const char* ext : {"png", "exr", "tif", "jpg"}) {
    SCOPED_TRACE(ext);
    const fs::path out_dir = d / ext;
    fs::create_directories(out_dir);
    const fs::path out = out_dir / (std::string("x.") + ext);
    const Outcome r = glint_with_small_files(
        {"render", "-q", (d / "s.glint").string(), "-o", out.string()}, d / "err.txt");
    ASSERT_TRUE(r.exited) << "killed by a signal";
    EXPECT_EQ(r.code, 1);
    // libjpeg's own handler would print "Output file write error --- out of disk space?"
    // and exit(1) from inside OIIO, leaving the temporary file.
    EXPECT_EQ(r.err, "glint: error: cannot write \"" + out.string() + "\": File too large\n");
    EXPECT_EQ(names_in(out_dir), std::set<std::string>{}) << "no temporary or partial file";
  }
}

TEST(WriteFaults, TheSameRenderWithoutTheLimitIsWritten) {
  // The control: the limit, not the scene or the format, is what fails above.
  const fs::path d = scratch("control");
  std::ofstream(d / "s.glint") << kScene;
  std::string cmd = std::string("'") + GLINT_EXE + "' render -q '" + (d / "s.glint").string() + "'";
  for (const char* ext : {"png", "exr", "tif", "jpg"}) {
    cmd += " -o '" + (d / (std::string("x.") + ext)).string() + "'";
  }
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const char* ext : {"png", "exr", "tif", "jpg"}) {
    EXPECT_GT(fs::file_size(d / (std::string("x.") + ext)), kFileSizeLimit) << ext;
  }
}

glint::FloatImage grey_image() {
  glint::FloatImage img;
  img.width = 4;
  img.height = 2;
  img.channel_names = {"R", "G", "B"};
  img.pixels.assign(4 * 2 * 3, 0.5f);
  return img;
}

TEST(WriteFaults, ALinkToAFileIsRefusedAndBothAreLeftAsTheyWere) {
  const fs::path d = scratch("link");
  std::ofstream(d / "target.png") << "old";
  fs::create_symlink("target.png", d / "x.png");
  glint::Diagnostics diags;
  EXPECT_FALSE(write_image((d / "x.png").string(), grey_image(), {PixelType::uint8, {}}, diags));
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].message,
            "cannot write \"" + (d / "x.png").string() +
                "\": it is a symbolic link (to \"target.png\"); glint does not write through or "
                "replace links: write to the target, or remove the link");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "x.png")));
  EXPECT_EQ(fs::read_symlink(d / "x.png"), "target.png");
  EXPECT_EQ(slurp(d / "target.png"), "old");
  EXPECT_EQ(names_in(d), (std::set<std::string>{"target.png", "x.png"}));
}

TEST(WriteFaults, ADanglingLinkIsRefusedAndNothingIsCreated) {
  const fs::path d = scratch("dangling");
  fs::create_symlink("nowhere/y.png", d / "x.png");
  glint::Diagnostics diags;
  EXPECT_FALSE(write_image((d / "x.png").string(), grey_image(), {PixelType::uint8, {}}, diags));
  EXPECT_FALSE(write_file_atomic((d / "x.png").string(), "text", diags));
  ASSERT_EQ(diags.items().size(), 2u);
  for (const auto& item : diags.items()) {
    EXPECT_EQ(item.message, "cannot write \"" + (d / "x.png").string() +
                                "\": it is a symbolic link (to \"nowhere/y.png\"); glint does not "
                                "write through or replace links: write to the target, or remove "
                                "the link");
  }
  EXPECT_EQ(fs::read_symlink(d / "x.png"), "nowhere/y.png");
  EXPECT_EQ(names_in(d), std::set<std::string>{"x.png"});
}

TEST(WriteFaults, TheCliRefusesALinkAsOutputAndExitsOne) {
  const fs::path d = scratch("cli_link");
  std::ofstream(d / "s.glint") << kScene;
  std::ofstream(d / "real.png") << "old";
  fs::create_symlink(d / "real.png", d / "x.png");
  const std::string cmd = std::string("'") + GLINT_EXE + "' render -q '" +
                          (d / "s.glint").string() + "' -o '" + (d / "x.png").string() + "' 2>'" +
                          (d / "err.txt").string() + "'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_EQ(slurp(d / "err.txt"), "glint: error: cannot write \"" + (d / "x.png").string() +
                                      "\": it is a symbolic link (to \"" +
                                      (d / "real.png").string() +
                                      "\"); glint does not write through or replace links: "
                                      "write to the target, or remove the link\n");
  EXPECT_EQ(slurp(d / "real.png"), "old");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "x.png")));
}

}  // namespace
