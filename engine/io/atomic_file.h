// Whole-file reads and durable atomic writes, shared by every writer of maps, images, videos,
// tables and run folders: a reader never sees a half-written file, a failed write keeps the
// old one, and a completed write survives a power cut (file fsync, rename, folder fsync; see
// docs/architecture.md). The one place of the tree that renames files into place.
#pragma once

#include <optional>
#include <string>

namespace engine {

/// The temporary file a write of `path` goes through: `<path>.tmp.<pid>`, in the same folder
/// (a rename within one file system is atomic).
std::string temporaryPath(const std::string& path);

/// Writes `bytes` to `path` atomically and durably: writes temporaryPath(path), fsyncs it,
/// renames it over `path` and fsyncs the folder. On failure returns false and sets `error` to
/// "cannot write '<path>': <reason>"; the temporary file is removed and `path` keeps its old
/// content (only a failed fsync of the folder, after the rename, leaves the new content).
bool writeFileAtomic(const std::string& path, const std::string& bytes, std::string& error);

/// Reads a whole file; on failure returns nullopt and sets `error` ("<path>: <reason>").
std::optional<std::string> readFile(const std::string& path, std::string& error);

/// fsyncs the folder `dir` (its entries: created, renamed, removed files) to disk. False with
/// `error` "cannot sync folder '<dir>': <reason>" on failure.
bool syncDirectory(const std::string& dir, std::string& error);

/// Renames `from` to `to` (a file or a folder, same file system) and fsyncs the folder(s)
/// holding them, so the new name is on disk. False with `error` "cannot rename '<from>' to
/// '<to>': <reason>" on failure (then nothing moved unless only the folder fsync failed).
bool renameDurably(const std::string& from, const std::string& to, std::string& error);

/// A file produced by a streaming writer (a PNG or video library that opens the file itself):
/// the writer writes tempPath(); commit() fsyncs it, renames it to path() and fsyncs the
/// folder. Destroyed without a successful commit, it removes the temporary file, so a failed
/// or abandoned write leaves path() as it was and nothing else behind.
class AtomicFile {
 public:
  /// Prepares a write of `path`; creates nothing yet.
  explicit AtomicFile(std::string path);
  /// Removes the temporary file unless committed.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The final name.
  const std::string& path() const { return path_; }
  /// Where the writer writes: temporaryPath(path()).
  const std::string& tempPath() const { return tmp_; }
  /// Makes the closed temporary file the content of path() (fsync, rename, folder fsync).
  /// False with `error` "cannot write '<path>': <reason>" on failure; the temporary file is
  /// removed either way.
  bool commit(std::string& error);
  /// Removes the temporary file now (a failed write); commit() is no longer possible.
  void discard();

 private:
  std::string path_;
  std::string tmp_;
  bool done_ = false;
};

}  // namespace engine
