#include "app/lab/experiment/compare.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "engine/io/atomic_file.h"

namespace fs = std::filesystem;

namespace lab::experiment {
namespace {

std::set<std::string> entries(const fs::path& dir, bool directories) {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (directories && e.is_directory() && name.find(".part-") == std::string::npos)
      out.insert(name);
    if (!directories && e.is_regular_file()) out.insert(name);
  }
  return out;
}

// The fields of timeFields() that belong to `file`; "*" if the whole file is left out.
std::vector<std::string> fieldsOf(const std::string& file) {
  std::vector<std::string> out;
  for (const std::string& f : timeFields()) {
    const size_t colon = f.find(": ");
    if (colon == std::string::npos && f == file) return {"*"};
    if (colon != std::string::npos && f.substr(0, colon) == file)
      out.push_back(f.substr(colon + 2));
  }
  return out;
}

// `text` without the given JSON keys (top level) or CSV columns.
std::string strip(const std::string& file, const std::string& text,
                  const std::vector<std::string>& fields) {
  if (fields.empty()) return text;
  if (file.size() > 5 && file.substr(file.size() - 5) == ".json") {
    auto j = nlohmann::ordered_json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return text;
    for (const std::string& f : fields) j.erase(f);
    return j.dump(2);
  }
  // CSV: drop the named columns of the header from every row.
  std::istringstream in(text);
  std::string line, out;
  std::vector<bool> keep;
  for (bool header = true; std::getline(in, line); header = false) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (header)
      for (const std::string& c : cells)
        keep.push_back(std::find(fields.begin(), fields.end(), c) == fields.end());
    std::string row;
    for (size_t i = 0; i < cells.size(); ++i)
      if (i >= keep.size() || keep[i]) row += (row.empty() ? "" : ",") + cells[i];
    out += row + "\n";
  }
  return out;
}

}  // namespace

const std::vector<std::string>& timeFields() {
  static const std::vector<std::string> fields = {
      "episodes.csv: wall_s",       "summary.json: seconds",        "summary.json: actions_per_s",
      "measures.json: cpu_seconds", "measures.json: actions_per_s", "timing.json"};
  return fields;
}

bool compareCellFolders(const std::string& a, const std::string& b,
                        std::vector<std::string>& differences, std::string& error) {
  differences.clear();
  const fs::path ca = fs::path(a) / "cells", cb = fs::path(b) / "cells";
  for (const fs::path& p : {ca, cb})
    if (!fs::is_directory(p)) {
      error = p.string() + ": no such folder";
      return false;
    }
  const std::set<std::string> ka = entries(ca, true), kb = entries(cb, true);
  for (const std::string& k : ka)
    if (!kb.count(k)) differences.push_back(k + ": only in " + a);
  for (const std::string& k : kb)
    if (!ka.count(k)) differences.push_back(k + ": only in " + b);
  for (const std::string& k : ka) {
    if (!kb.count(k)) continue;
    const std::set<std::string> fa = entries(ca / k, false), fb = entries(cb / k, false);
    for (const std::string& f : fa)
      if (!fb.count(f)) differences.push_back(k + "/" + f + ": only in " + a);
    for (const std::string& f : fb)
      if (!fa.count(f)) differences.push_back(k + "/" + f + ": only in " + b);
    for (const std::string& f : fa) {
      if (!fb.count(f)) continue;
      const std::vector<std::string> fields = fieldsOf(f);
      if (fields.size() == 1 && fields[0] == "*") continue;
      auto ta = engine::readFile((ca / k / f).string(), error);
      auto tb = engine::readFile((cb / k / f).string(), error);
      if (!ta || !tb) return false;
      if (strip(f, *ta, fields) != strip(f, *tb, fields))
        differences.push_back(k + "/" + f + ": differs");
    }
  }
  return differences.empty();
}

}  // namespace lab::experiment
