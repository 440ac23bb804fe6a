#include "engine/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>

#include "tests/engine/map/temp_dir.h"

namespace engine {
namespace {

using test::readBytes;
using test::TempDir;
using test::writeBytes;

TEST(AtomicFile, WritesAndLeavesNoTemporaryFile) {
  TempDir dir;
  std::string error;
  ASSERT_TRUE(writeFileAtomic(dir.file("a.txt"), "hello\n", error)) << error;
  EXPECT_EQ(readBytes(dir.file("a.txt")), "hello\n");
  ASSERT_TRUE(writeFileAtomic(dir.file("a.txt"), "replaced", error)) << error;
  EXPECT_EQ(readBytes(dir.file("a.txt")), "replaced");
  EXPECT_EQ(dir.listing(), "a.txt");
}

TEST(AtomicFile, MissingFolderFailsWithMessage) {
  TempDir dir;
  std::string error;
  const std::string path = dir.file("missing/a.txt");
  EXPECT_FALSE(writeFileAtomic(path, "x", error));
  EXPECT_EQ(error, "cannot write '" + path + "': No such file or directory");
  EXPECT_EQ(dir.listing(), "");
}

TEST(AtomicFile, FailedRenameKeepsTargetAndRemovesTemporary) {
  TempDir dir;
  // The target is a non-empty folder: the temporary file is written, the rename fails.
  std::filesystem::create_directories(dir.path() / "target" / "inside");
  std::string error;
  const std::string path = dir.file("target");
  EXPECT_FALSE(writeFileAtomic(path, "x", error));
  EXPECT_EQ(error.rfind("cannot write '" + path + "': ", 0), 0u) << error;
  EXPECT_EQ(dir.listing(), "target");
  EXPECT_TRUE(std::filesystem::is_directory(dir.path() / "target" / "inside"));
}

TEST(AtomicFile, FailedWriteKeepsOldContent) {
  TempDir dir;
  const std::string path = dir.file("old.txt");
  writeBytes(path, "old content");
  // Make writes beyond 4 KiB fail with EFBIG (instead of SIGXFSZ) for this test only.
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto* oldHandler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  const bool ok = writeFileAtomic(path, std::string(1 << 20, 'x'), error);
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, oldHandler);
  EXPECT_FALSE(ok);
  EXPECT_EQ(error, "cannot write '" + path + "': File too large");
  EXPECT_EQ(readBytes(path), "old content");
  EXPECT_EQ(dir.listing(), "old.txt");
}

TEST(AtomicFile, ReadFileReportsMissingFileAndFolders) {
  TempDir dir;
  std::string error;
  EXPECT_FALSE(readFile(dir.file("none.json"), error));
  EXPECT_EQ(error, dir.file("none.json") + ": cannot open: No such file or directory");
  EXPECT_FALSE(readFile(dir.path().string(), error));
  EXPECT_EQ(error, dir.path().string() + ": is a directory");
  writeBytes(dir.file("empty"), "");
  std::optional<std::string> empty = readFile(dir.file("empty"), error);
  ASSERT_TRUE(empty);
  EXPECT_EQ(*empty, "");
}

}  // namespace
}  // namespace engine
