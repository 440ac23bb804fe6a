#include "engine/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cassert>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

namespace engine {

namespace {

std::string reason() { return std::strerror(errno); }

// The folder holding `path` ("." for a bare file name).
std::string folderOf(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

// Writes all bytes to an open descriptor, retrying short writes and interrupts.
bool writeAll(int fd, const std::string& bytes) {
  const char* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  return true;
}

// Opens `path` with `flags` and fsyncs it: a file's data or a folder's entries reach the disk.
// fsync acts on the inode, so a fresh descriptor flushes what another one wrote.
bool syncPath(const std::string& path, int flags, std::string& why) {
  int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) {
    why = reason();
    return false;
  }
  bool ok = ::fsync(fd) == 0;
  if (!ok) why = reason();
  if (::close(fd) != 0 && ok) {
    ok = false;
    why = reason();
  }
  return ok;
}

// The one rename of the tree: moves `from` to `to`, then fsyncs the folder(s) whose entries
// changed, since the rename is durable only once the folder is on disk. `why` says which step
// failed.
bool moveAndSync(const std::string& from, const std::string& to, std::string& why) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    why = reason();
    return false;
  }
  std::string folderError;
  const std::string toDir = folderOf(to);
  const std::string fromDir = folderOf(from);
  if (!syncDirectory(toDir, folderError) ||
      (std::filesystem::path(fromDir) != std::filesystem::path(toDir) &&
       !syncDirectory(fromDir, folderError))) {
    why = folderError;
    return false;
  }
  return true;
}

}  // namespace

std::string temporaryPath(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

bool syncDirectory(const std::string& dir, std::string& error) {
  std::string why;
  if (syncPath(dir, O_RDONLY | O_DIRECTORY, why)) return true;
  error = "cannot sync folder '" + dir + "': " + why;
  return false;
}

bool renameDurably(const std::string& from, const std::string& to, std::string& error) {
  std::string why;
  if (moveAndSync(from, to, why)) return true;
  error = "cannot rename '" + from + "' to '" + to + "': " + why;
  return false;
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(temporaryPath(path_)) {}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() {
  if (done_) return;
  done_ = true;
  std::remove(tmp_.c_str());
}

bool AtomicFile::commit(std::string& error) {
  assert(!done_ && "AtomicFile committed or discarded twice");
  // Data must be on disk before the rename makes it visible under the real name.
  std::string why;
  const bool ok = syncPath(tmp_, O_RDONLY, why) && moveAndSync(tmp_, path_, why);
  // After a failed rename the temporary file is still there; after a successful one this
  // removes nothing.
  if (!ok) std::remove(tmp_.c_str());
  done_ = true;
  if (!ok) error = "cannot write '" + path_ + "': " + why;
  return ok;
}

bool writeFileAtomic(const std::string& path, const std::string& bytes, std::string& error) {
  AtomicFile file(path);
  int fd = ::open(file.tempPath().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    error = "cannot write '" + path + "': " + reason();
    return false;
  }
  bool ok = writeAll(fd, bytes);
  std::string why = ok ? std::string() : reason();
  if (::close(fd) != 0 && ok) {
    ok = false;
    why = reason();
  }
  if (!ok) {
    error = "cannot write '" + path + "': " + why;
    return false;  // ~AtomicFile removes the temporary file
  }
  return file.commit(error);
}

std::optional<std::string> readFile(const std::string& path, std::string& error) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    error = path + ": is a directory";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open: " + reason();
    return std::nullopt;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    error = path + ": read error";
    return std::nullopt;
  }
  return ss.str();
}

}  // namespace engine
