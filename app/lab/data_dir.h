// Where the shipped data (maps/, experiments/) is read from, so the program works installed
// (share/rlpr-lab beside bin/), from a build tree, or with RLPR_DATA_DIR (README.md "Install").
#pragma once

#include <string>

namespace lab {

/// The data folder and how it was found.
struct DataDir {
  std::string path;    ///< the folder ("" if none was found)
  std::string source;  ///< how: "RLPR_DATA_DIR", "installed", "build tree" or "none"
  std::string error;   ///< why RLPR_DATA_DIR or the build tree's pointer file is unusable
};

/// Finds the data folder: $RLPR_DATA_DIR if set (it must be a folder); else the folder named in
/// the file `rlpr-lab-data` next to the executable (written by CMake into the build tree); else
/// `BIN/../share/rlpr-lab` relative to the executable if it exists. Looked up once.
const DataDir& dataDir();

/// Finds the data folder from these inputs (the testable core of dataDir()): `env` is the value
/// of RLPR_DATA_DIR (nullptr if unset), `exeDir` the executable's folder.
DataDir findDataDir(const char* env, const std::string& exeDir);

/// A user's path as it is if it exists or is absolute; else, if it is relative and exists under
/// the data folder (a shipped name like "maps/office.json"), the path there; else as given.
std::string resolveDataPath(const std::string& path);

/// resolveDataPath against an explicit data folder (for tests).
std::string resolveDataPath(const std::string& path, const DataDir& data);

/// True if `path` lies inside `folder` (both made absolute and normal; "" folder: false). The
/// editor uses it for the installed data folder, whose shipped maps are not to be overwritten.
bool isInsideFolder(const std::string& path, const std::string& folder);

/// For an error about a relative `path` that was not found: where else it was looked for
/// (" (not in the working folder, nor in the data folder D found by SOURCE)"); "" if `path` is
/// absolute or exists.
std::string dataPathNote(const std::string& path);

}  // namespace lab
