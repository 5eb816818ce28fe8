#include "glint/core/source_manager.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

namespace glint {
namespace {

TEST(SourceManager, LineLookup) {
  SourceManager sm;
  uint32_t f = sm.add("a.glint", "first\nsecond\r\n\nlast");
  EXPECT_EQ(sm.name(f), "a.glint");
  EXPECT_EQ(sm.line_text(f, 1), "first");
  EXPECT_EQ(sm.line_text(f, 2), "second");  // \r stripped
  EXPECT_EQ(sm.line_text(f, 3), "");
  EXPECT_EQ(sm.line_text(f, 4), "last");
  EXPECT_EQ(sm.line_text(f, 5), "");  // past the end
  EXPECT_EQ(sm.line_text(f, 0), "");
}

TEST(SourceManager, TrailingNewlineAndIncludedFrom) {
  SourceManager sm;
  uint32_t a = sm.add("a", "x\n");
  uint32_t b = sm.add("b", "y", FileLoc{a, 1, 1, 7});
  EXPECT_EQ(sm.file_count(), 2u);
  EXPECT_EQ(sm.line_text(a, 1), "x");
  EXPECT_EQ(sm.line_text(a, 2), "");
  EXPECT_EQ(sm.included_from(a).file, FileLoc::kNoFile);
  EXPECT_EQ(sm.included_from(b).file, a);
  EXPECT_EQ(sm.included_from(b).length, 7u);
}

TEST(SourceManager, LoadsFilesAndReportsErrors) {
  auto path = std::filesystem::temp_directory_path() / "glint_sm_test.glint";
  { std::ofstream(path) << "glint 1\nimage { }\n"; }
  SourceManager sm;
  std::string error;
  auto id = sm.load(path.string(), kNoLoc, 1024, error);
  ASSERT_TRUE(id);
  EXPECT_EQ(sm.text(*id), "glint 1\nimage { }\n");
  EXPECT_EQ(sm.line_text(*id, 2), "image { }");
  std::filesystem::remove(path);

  EXPECT_FALSE(sm.load("/nonexistent/dir/x.glint", kNoLoc, 1024, error));
  EXPECT_EQ(error, "No such file or directory");
  EXPECT_FALSE(sm.load(std::filesystem::temp_directory_path().string(), kNoLoc, 1024, error));
  EXPECT_EQ(error, "Is a directory");
}

TEST(SourceManager, RefusesDevicesPipesAndLargeFiles) {
  // /dev/zero never ends and a FIFO blocks: both are refused before they are opened.
  SourceManager sm;
  std::string error;
  EXPECT_FALSE(sm.load("/dev/zero", kNoLoc, 1024, error));
  EXPECT_EQ(error, "not a regular file");
  const auto fifo = std::filesystem::temp_directory_path() / "glint_sm_test.fifo";
  std::filesystem::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(sm.load(fifo.string(), kNoLoc, 1024, error));
  EXPECT_EQ(error, "not a regular file");
  std::filesystem::remove(fifo);
  const auto big = std::filesystem::temp_directory_path() / "glint_sm_big.glint";
  { std::ofstream(big) << std::string(1025, 'x'); }
  EXPECT_FALSE(sm.load(big.string(), kNoLoc, 1024, error));
  EXPECT_EQ(error, "file is too large (1025 bytes; the limit is 0 MiB)");
  std::filesystem::remove(big);
  EXPECT_EQ(sm.file_count(), 0u);
}

TEST(SourceManager, BudgetCountsFilesAndBytesBeforeReading) {
  const auto dir = std::filesystem::temp_directory_path() / "glint_sm_budget";
  std::filesystem::create_directories(dir);
  const auto a = dir / "a.glint";
  { std::ofstream(a) << std::string(100, 'a'); }
  SourceManager sm;
  sm.add("<text>", std::string(50, 't'));
  sm.set_budget(3, 260, "--files", "--bytes");
  std::string error;
  ASSERT_TRUE(sm.load(a.string(), kNoLoc, 1024, error));
  EXPECT_FALSE(sm.over_budget());
  ASSERT_TRUE(sm.load(a.string(), kNoLoc, 1024, error));
  EXPECT_EQ(sm.total_bytes(), 250u);
  // The third file would be the fourth source, and 350 bytes.
  EXPECT_FALSE(sm.load(a.string(), kNoLoc, 1024, error));
  EXPECT_TRUE(sm.over_budget());
  EXPECT_EQ(error, "the scene would read more than 3 files, the limit (--files raises it)");
  sm.set_budget(10, 260, "--files", "--bytes");
  EXPECT_FALSE(sm.load(a.string(), kNoLoc, 1024, error));
  EXPECT_TRUE(sm.over_budget());
  EXPECT_EQ(error,
            "with this file the scene's sources would total 350 bytes, over the limit of 260 "
            "(--bytes raises it)");
  EXPECT_EQ(sm.file_count(), 3u);
  // A failure of another kind is not a budget failure.
  EXPECT_FALSE(sm.load((dir / "missing").string(), kNoLoc, 1024, error));
  EXPECT_FALSE(sm.over_budget());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace glint
