// Temporary files: glint's exact name pattern, the removal of those a killed glint left
// behind (and nothing else), and atomic text files.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "glint/io/image_writer.h"

namespace fs = std::filesystem;
using namespace glint::io;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(GLINT_BINARY_DIR) / "temp_files_test" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void touch(const fs::path& p) {
  std::ofstream(p) << "x";
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

// A PID that was just a process and is none now.
long dead_pid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);
  return long(child);
}

TEST(TempFiles, NamePattern) {
  EXPECT_EQ(temp_path_for("out/a.png", 123, 4), "out/.a.tmp-123-4.png");
  EXPECT_EQ(temp_path_for("b.exr", 7, 0), ".b.tmp-7-0.exr");
  EXPECT_EQ(temp_path_for("d/report.json", 9, 1), "d/.report.tmp-9-1.json");
}

TEST(TempFiles, StaleOnesOfDeadProcessesAreRemovedAndNothingElse) {
  const fs::path d = scratch("stale");
  const long dead = dead_pid();
  const std::string stale1 = fs::path(temp_path_for("a.png", dead, 0)).filename().string();
  const std::string stale2 = fs::path(temp_path_for("b.c.exr", dead, 12)).filename().string();
  const std::string live = fs::path(temp_path_for("a.png", long(getppid()), 0)).filename().string();
  const std::string mine = fs::path(temp_path_for("a.png", long(getpid()), 0)).filename().string();
  const std::set<std::string> kept = {
      live,
      mine,
      "a.png",
      "a.tmp-" + std::to_string(dead) + "-0.png",       // no leading dot
      ".a.tmp-" + std::to_string(dead) + "-0.png.bak",  // another extension after it
      ".a.tmp-" + std::to_string(dead) + "-x.png",      // N not a number
      ".a.tmp--0.png",                                  // no PID
  };
  for (const std::string& n : kept) touch(d / n);
  touch(d / stale1);
  touch(d / stale2);
  fs::create_directories(d / fmt::format(".c.tmp-{}-0", dead));
  EXPECT_EQ(remove_stale_temp_files(d.string()), 2);
  std::set<std::string> expected = kept;
  expected.insert(fmt::format(".c.tmp-{}-0", dead));  // a directory is not a temp file
  EXPECT_EQ(names_in(d), expected);
  EXPECT_EQ(remove_stale_temp_files((d / "missing").string()), 0);
}

TEST(TempFiles, WriteFileAtomic) {
  const fs::path d = scratch("atomic");
  glint::Diagnostics diags;
  ASSERT_TRUE(write_file_atomic((d / "r.json").string(), "{}\n", diags));
  std::ifstream in(d / "r.json");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "{}\n");
  EXPECT_EQ(names_in(d), std::set<std::string>{"r.json"});
  EXPECT_FALSE(write_file_atomic((d / "no/r.json").string(), "{}", diags));
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].message, "cannot write \"" + (d / "no/r.json").string() +
                                          "\": directory \"" + (d / "no").string() +
                                          "\" does not exist");
}

TEST(TempFiles, EveryWriteGivesItsSlotBack) {
  // A finished write leaves no slot of the in-flight table taken: 2 * kMaxTempFiles writes
  // in a row all succeed.
  const fs::path d = scratch("slots");
  glint::Diagnostics diags;
  for (int i = 0; i < 2 * kMaxTempFiles; ++i) {
    ASSERT_TRUE(write_file_atomic((d / "f.txt").string(), std::to_string(i), diags)) << i;
  }
  EXPECT_EQ(names_in(d), std::set<std::string>{"f.txt"});
}

}  // namespace
