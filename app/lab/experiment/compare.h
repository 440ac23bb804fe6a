// Reproducibility check of two experiment folders: the same cells with the same bytes, apart
// from the fields that measure wall-clock or CPU time.
#pragma once

#include <string>
#include <vector>

namespace lab::experiment {

/// The fields that may differ between two runs of the same cell: "file: field" (a JSON key, or
/// a CSV column), or "file" for a file that holds nothing else.
const std::vector<std::string>& timeFields();

/// Compares DIR_A/cells and DIR_B/cells: the same cell folders, the same files, the same bytes
/// once timeFields() are left out. Each difference is one line in `differences` ("KEY/file:
/// what"); false if there is any, or with `error` set if a folder cannot be read.
bool compareCellFolders(const std::string& a, const std::string& b,
                        std::vector<std::string>& differences, std::string& error);

}  // namespace lab::experiment
