#include "engine/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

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

TEST(AtomicFile, TemporaryFileIsInTheSameFolderAndNamesTheProcess) {
  EXPECT_EQ(temporaryPath("/a/b/run.json"), "/a/b/run.json.tmp." + std::to_string(::getpid()));
}

TEST(AtomicFile, OverwriteKeepsOnlyTheNewBytes) {
  TempDir dir;
  const std::string path = dir.file("table.bin");
  writeBytes(path, std::string(10000, 'o'));
  std::string error;
  ASSERT_TRUE(writeFileAtomic(path, "new", error)) << error;
  EXPECT_EQ(readBytes(path), "new");
  ASSERT_TRUE(writeFileAtomic(path, "", error)) << error;
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(readBytes(path), "");
  EXPECT_EQ(dir.listing(), "table.bin");
}

TEST(AtomicFile, FolderThatIsAFileFailsAndLeavesItAlone) {
  TempDir dir;
  // A path under a regular file: ENOTDIR even for root, who may write into read-only folders.
  writeBytes(dir.file("plain"), "old bytes\n");
  const std::string path = dir.file("plain/a.txt");
  std::string error;
  EXPECT_FALSE(writeFileAtomic(path, "x", error));
  EXPECT_EQ(error, "cannot write '" + path + "': Not a directory");
  EXPECT_EQ(readBytes(dir.file("plain")), "old bytes\n");
  EXPECT_EQ(dir.listing(), "plain");
}

TEST(AtomicFile, BareFileNameWritesIntoTheWorkingFolder) {
  TempDir dir;
  const std::filesystem::path saved = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  std::string error;
  const bool ok = writeFileAtomic("bare.txt", "here", error);
  std::filesystem::current_path(saved);
  ASSERT_TRUE(ok) << error;
  EXPECT_EQ(readBytes(dir.file("bare.txt")), "here");
  EXPECT_EQ(dir.listing(), "bare.txt");
}

TEST(AtomicFile, StreamedFileAppearsOnlyAtCommit) {
  TempDir dir;
  const std::string path = dir.file("video.mp4");
  writeBytes(path, "old video");
  AtomicFile file(path);
  EXPECT_EQ(file.path(), path);
  EXPECT_EQ(file.tempPath(), temporaryPath(path));
  writeBytes(file.tempPath(), "new video");
  EXPECT_EQ(readBytes(path), "old video");
  std::string error;
  ASSERT_TRUE(file.commit(error)) << error;
  EXPECT_EQ(readBytes(path), "new video");
  EXPECT_EQ(dir.listing(), "video.mp4");
}

TEST(AtomicFile, UncommittedFileLeavesNothing) {
  TempDir dir;
  const std::string path = dir.file("image.png");
  writeBytes(path, "old image");
  {
    AtomicFile file(path);
    writeBytes(file.tempPath(), "half an image");
    EXPECT_EQ(dir.listing(), "image.png image.png.tmp." + std::to_string(::getpid()));
  }
  EXPECT_EQ(readBytes(path), "old image");
  EXPECT_EQ(dir.listing(), "image.png");
  {
    AtomicFile file(dir.file("never.png"));
    writeBytes(file.tempPath(), "abandoned");
    file.discard();
    EXPECT_EQ(dir.listing(), "image.png");
  }
  EXPECT_EQ(dir.listing(), "image.png");
}

TEST(AtomicFile, FailedCommitKeepsTargetAndRemovesTemporary) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "target" / "inside");
  const std::string path = dir.file("target");
  AtomicFile file(path);
  writeBytes(file.tempPath(), "x");
  std::string error;
  EXPECT_FALSE(file.commit(error));
  EXPECT_EQ(error.rfind("cannot write '" + path + "': ", 0), 0u) << error;
  EXPECT_EQ(dir.listing(), "target");
  EXPECT_TRUE(std::filesystem::is_directory(dir.path() / "target" / "inside"));
}

TEST(AtomicFile, CommitWithoutATemporaryFileFails) {
  TempDir dir;
  const std::string path = dir.file("never-written.png");
  AtomicFile file(path);
  std::string error;
  EXPECT_FALSE(file.commit(error));
  EXPECT_EQ(error, "cannot write '" + path + "': No such file or directory");
  EXPECT_EQ(dir.listing(), "");
}

TEST(SyncDirectory, SyncsAFolderAndNamesAMissingOne) {
  TempDir dir;
  std::string error;
  EXPECT_TRUE(syncDirectory(dir.path().string(), error)) << error;
  EXPECT_TRUE(syncDirectory(".", error)) << error;
  const std::string missing = dir.file("missing");
  EXPECT_FALSE(syncDirectory(missing, error));
  EXPECT_EQ(error, "cannot sync folder '" + missing + "': No such file or directory");
  writeBytes(dir.file("plain"), "a file");
  EXPECT_FALSE(syncDirectory(dir.file("plain"), error));
  EXPECT_EQ(error, "cannot sync folder '" + dir.file("plain") + "': Not a directory");
}

TEST(RenameDurably, MovesAFolderWithItsFiles) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "cell.part" / "sub");
  writeBytes(dir.file("cell.part/eval.csv"), "episode\n");
  std::string error;
  ASSERT_TRUE(renameDurably(dir.file("cell.part"), dir.file("cell"), error)) << error;
  EXPECT_EQ(dir.listing(), "cell");
  EXPECT_EQ(readBytes(dir.file("cell/eval.csv")), "episode\n");
  // Across folders: both folders' entries change.
  std::filesystem::create_directories(dir.path() / "other");
  ASSERT_TRUE(renameDurably(dir.file("cell"), dir.file("other/cell"), error)) << error;
  EXPECT_EQ(dir.listing(), "other");
  EXPECT_EQ(readBytes(dir.file("other/cell/eval.csv")), "episode\n");
}

TEST(RenameDurably, FailureNamesBothAndMovesNothing) {
  TempDir dir;
  const std::string from = dir.file("absent");
  const std::string to = dir.file("there");
  std::string error;
  EXPECT_FALSE(renameDurably(from, to, error));
  EXPECT_EQ(error, "cannot rename '" + from + "' to '" + to + "': No such file or directory");
  // A finished folder of the same name stands: the rename onto it fails, both stay.
  std::filesystem::create_directories(dir.path() / "part");
  writeBytes(dir.file("part/a"), "mine");
  std::filesystem::create_directories(dir.path() / "done");
  writeBytes(dir.file("done/a"), "theirs");
  EXPECT_FALSE(renameDurably(dir.file("part"), dir.file("done"), error));
  EXPECT_EQ(error.rfind("cannot rename '" + dir.file("part") + "' to '" + dir.file("done") + "': ",
                        0),
            0u)
      << error;
  EXPECT_EQ(readBytes(dir.file("done/a")), "theirs");
  EXPECT_EQ(readBytes(dir.file("part/a")), "mine");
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
