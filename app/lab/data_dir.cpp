#include "app/lab/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace fs = std::filesystem;

namespace lab {

namespace {

// The build tree's pointer file: one line, the source folder (written by CMakeLists.txt).
constexpr const char* kPointerFile = "rlpr-lab-data";

// The installed layout: the data folder relative to the executable's folder (from CMake's
// install directories, e.g. "../share/rlpr-lab").
#ifndef RLPR_INSTALL_DATA_REL
#error "RLPR_INSTALL_DATA_REL is set by app/CMakeLists.txt"
#endif

std::string executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

}  // namespace

DataDir findDataDir(const char* env, const std::string& exeDir) {
  DataDir d;
  std::error_code ec;
  if (env != nullptr) {
    d.source = "RLPR_DATA_DIR";
    if (*env == '\0' || !fs::is_directory(env, ec)) {
      d.source = "none";
      d.error = std::string("RLPR_DATA_DIR='") + env +
                "': no such folder (it names the data folder with maps/ and experiments/; unset "
                "it to use the installed one)";
      return d;
    }
    d.path = env;
    return d;
  }
  if (!exeDir.empty()) {
    const fs::path pointer = fs::path(exeDir) / kPointerFile;
    if (fs::exists(pointer, ec)) {
      std::ifstream in(pointer);
      std::string line;
      std::getline(in, line);
      if (!line.empty() && fs::is_directory(line, ec)) {
        d.path = line;
        d.source = "build tree";
        return d;
      }
      d.error = pointer.string() + ": line 1 names no folder ('" + line + "')";
    }
    const fs::path installed = fs::path(exeDir) / RLPR_INSTALL_DATA_REL;
    if (fs::is_directory(installed, ec)) {
      d.path = installed.lexically_normal().string();
      d.source = "installed";
      return d;
    }
  }
  d.source = "none";
  return d;
}

const DataDir& dataDir() {
  static const DataDir d = findDataDir(std::getenv("RLPR_DATA_DIR"), executableDir());
  return d;
}

std::string resolveDataPath(const std::string& path, const DataDir& data) {
  std::error_code ec;
  const fs::path p(path);
  if (path.empty() || p.is_absolute() || fs::exists(p, ec) || data.path.empty()) return path;
  const fs::path shipped = fs::path(data.path) / p;
  return fs::exists(shipped, ec) ? shipped.string() : path;
}

std::string resolveDataPath(const std::string& path) { return resolveDataPath(path, dataDir()); }

std::string dataPathNote(const std::string& path) {
  std::error_code ec;
  const fs::path p(path);
  if (path.empty() || p.is_absolute() || fs::exists(p, ec)) return "";
  const DataDir& d = dataDir();
  if (!d.path.empty())
    return " (not in the working folder, nor in the data folder " + d.path + ", " + d.source + ")";
  if (!d.error.empty()) return " (not in the working folder; no data folder: " + d.error + ")";
  return " (not in the working folder; no data folder found: set RLPR_DATA_DIR)";
}

bool isInsideFolder(const std::string& path, const std::string& folder) {
  if (folder.empty() || path.empty()) return false;
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  const fs::path f = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec) return false;
  // Component by component: /a/bc is not inside /a/b.
  auto pi = p.begin();
  for (auto fi = f.begin(); fi != f.end(); ++fi, ++pi) {
    if (fi->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *fi) return false;
  }
  return true;
}

}  // namespace lab
