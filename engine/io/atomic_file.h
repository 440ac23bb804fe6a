// Whole-file reads and atomic whole-file writes, shared by every writer of maps, run folders
// and tables: a reader never sees a half-written file, and a failed write keeps the old one.
#pragma once

#include <optional>
#include <string>

namespace engine {

/// Writes `bytes` to `path` atomically: writes `<path>.tmp.<pid>` in the same folder, flushes
/// it to disk and renames it over `path`. On failure returns false, sets `error` to a message
/// naming the path and the reason, removes the temporary file and leaves `path` untouched.
bool writeFileAtomic(const std::string& path, const std::string& bytes, std::string& error);

/// Reads a whole file; on failure returns nullopt and sets `error` ("<path>: <reason>").
std::optional<std::string> readFile(const std::string& path, std::string& error);

}  // namespace engine
