// OCIO config files: only a regular file is read, decided on the opened descriptor (a FIFO
// neither blocks nor is read, a folder is refused), and a config read from its text still
// resolves relative search paths and LUTs from its own folder.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "glint/color/color_pipeline.h"
#include "glint/core/error.h"

namespace fs = std::filesystem;
using glint::color::ColorPipeline;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(GLINT_BINARY_DIR) / "config_file_test" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// A call that could block forever runs in a child with an alarm: the test fails instead of
// hanging.
constexpr unsigned kChildSeconds = 20;

// What `open` throws, from a child process; "<hung>" if it ran past kChildSeconds.
std::string error_in_child(const std::function<void()>& open) {
  int fds[2];
  if (::pipe(fds) != 0) return "<no pipe>";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    ::alarm(kChildSeconds);
    std::string message = "<no error>";
    try {
      open();
    } catch (const glint::Error& e) {
      message = e.what();
    }
    (void)!::write(fds[1], message.data(), message.size());
    _exit(0);
  }
  ::close(fds[1]);
  std::string out;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;) out.append(buffer, size_t(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM) return "<hung>";
  return out;
}

TEST(ColorConfigFile, AFifoIsRefusedWithoutBlocking) {
  const fs::path d = scratch("fifo");
  const std::string fifo = (d / "config.ocio").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_in_child([&] { ColorPipeline::open(fifo, ""); }),
            "cannot load OCIO config \"" + fifo + "\": not a regular file");
  EXPECT_EQ(error_in_child([&] { ColorPipeline::open("", fifo); }),
            "cannot load OCIO config \"" + fifo + "\" (from $OCIO): not a regular file");
}

TEST(ColorConfigFile, AFolderIsRefused) {
  const fs::path d = scratch("folder");
  fs::create_directories(d / "config.ocio");
  const std::string folder = (d / "config.ocio").string();
  EXPECT_EQ(error_in_child([&] { ColorPipeline::open(folder, ""); }),
            "cannot load OCIO config \"" + folder + "\": not a regular file (a directory)");
  EXPECT_EQ(
      error_in_child([&] { ColorPipeline::open("", folder); }),
      "cannot load OCIO config \"" + folder + "\" (from $OCIO): not a regular file (a directory)");
}

// A 1D LUT halving its input, found through the config's relative search path.
constexpr const char* kHalfLut = R"(Version 1
From 0.0 1.0
Length 2
Components 1
{
0.0
0.5
}
)";

constexpr const char* kLutConfig = R"(ocio_profile_version: 2
search_path: luts
roles:
  default: lin
  scene_linear: lin
displays:
  d:
    - !<View> {name: v, colorspace: lin}
colorspaces:
  - !<ColorSpace>
    name: lin
  - !<ColorSpace>
    name: halved
    from_reference: !<FileTransform> {src: half.spi1d, interpolation: linear}
)";

TEST(ColorConfigFile, RelativeLutsResolveFromTheConfigsFolder) {
  const fs::path d = scratch("luts");
  fs::create_directories(d / "luts");
  std::ofstream(d / "luts" / "half.spi1d") << kHalfLut;
  std::ofstream(d / "config.ocio") << kLutConfig;
  // The working directory is not the config's folder: a relative path would miss the LUT.
  ASSERT_NE(fs::current_path(), d);
  ASSERT_FALSE(fs::exists("luts/half.spi1d"));
  const ColorPipeline p = ColorPipeline::open((d / "config.ocio").string(), "");
  float rgb[3] = {0.8f, 0.4f, 0.f};
  p.processor({"halved", "", ""}).apply_rgb(rgb, 1);
  EXPECT_FLOAT_EQ(rgb[0], 0.4f);
  EXPECT_FLOAT_EQ(rgb[1], 0.2f);
  EXPECT_FLOAT_EQ(rgb[2], 0.f);
}

TEST(ColorConfigFile, TheAswfConfigsLoadFromTheirText) {
  for (const char* name : {"cg-config-v1.0.0_aces-v1.3_ocio-v2.1.ocio",
                           "studio-config-v1.0.0_aces-v1.3_ocio-v2.1.ocio"}) {
    SCOPED_TRACE(name);
    const ColorPipeline p =
        ColorPipeline::open(std::string(GLINT_SHARED_DIR) + "/ocio/" + name, "");
    EXPECT_EQ(p.linear_source(), "Linear Rec.709 (sRGB)");
    EXPECT_EQ(p.processor({}).label(), "sRGB - Display / ACES 1.0 - SDR Video");
    // ACEScg is linear: 0.18 grey in Rec.709 primaries stays 0.18 grey.
    float rgb[3] = {0.18f, 0.18f, 0.18f};
    p.processor({"ACEScg", "", ""}).apply_rgb(rgb, 1);
    EXPECT_NEAR(rgb[0], 0.18f, 1e-5f);
    EXPECT_NEAR(rgb[1], 0.18f, 1e-5f);
    EXPECT_NEAR(rgb[2], 0.18f, 1e-5f);
  }
}

// glint itself, with a FIFO or a folder as --ocio or $OCIO: exit 1 with the error, under
// `timeout` so that a blocking open fails the test instead of hanging it.
TEST(ColorConfigFile, TheCliRefusesAFifoOrAFolderAsConfig) {
  const fs::path d = scratch("cli");
  std::ofstream(d / "s.glint") << "glint 1\nimage { size 8 8 }\ncamera { position [0 0 3] }\n"
                                  "object o { cube 1  material { diffuse [1 1 1] } }\n";
  ASSERT_EQ(::mkfifo((d / "fifo.ocio").c_str(), 0600), 0);
  fs::create_directories(d / "folder.ocio");
  for (const char* config : {"fifo.ocio", "folder.ocio"}) {
    const std::string path = (d / config).string();
    const std::string why = std::string(config) == "fifo.ocio" ? "not a regular file"
                                                               : "not a regular file (a directory)";
    for (const bool from_env : {false, true}) {
      SCOPED_TRACE(path + (from_env ? " as $OCIO" : " as --ocio"));
      const std::string cmd = std::string(from_env ? "OCIO='" + path + "' " : "env -u OCIO ") +
                              "timeout 60 '" + GLINT_EXE + "' render -q '" +
                              (d / "s.glint").string() + "' -o '" + (d / "x.png").string() + "'" +
                              (from_env ? "" : " --ocio '" + path + "'") + " 2>'" +
                              (d / "err.txt").string() + "'";
      const int status = std::system(cmd.c_str());
      ASSERT_TRUE(WIFEXITED(status));
      EXPECT_NE(WEXITSTATUS(status), 124) << "timed out";
      EXPECT_NE(WEXITSTATUS(status), 0);
      std::ifstream err(d / "err.txt");
      std::string line;
      std::getline(err, line);
      EXPECT_EQ(line, "glint: error: cannot load OCIO config \"" + path + "\"" +
                          (from_env ? " (from $OCIO)" : "") + ": " + why);
      EXPECT_FALSE(fs::exists(d / "x.png"));
    }
  }
}

}  // namespace
