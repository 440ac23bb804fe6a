// JSON reading/writing of TrainConfig through visitConfig (one field description, three uses).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "app/lab/config.h"

namespace lab {
namespace {

using nlohmann::ordered_json;

// Shortest decimal that reads back as exactly v.
std::string formatNumber(double v) {
  char buf[40];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// Writes every field into an ordered JSON object.
class JsonWriter : public ConfigVisitor {
 public:
  ordered_json root = ordered_json::object();
  void section(const char* name, const std::function<void()>& body) override {
    ordered_json* parent = cur_;
    (*parent)[name] = ordered_json::object();
    cur_ = &(*parent)[name];
    body();
    cur_ = parent;
  }
  void number(const char* name, double& v, double, double) override { (*cur_)[name] = v; }
  void integer(const char* name, int& v, int, int) override { (*cur_)[name] = v; }
  void seed(const char* name, uint64_t& v) override { (*cur_)[name] = v; }
  void flag(const char* name, bool& v) override { (*cur_)[name] = v; }
  void choice(const char* name, std::string& v, const std::vector<std::string>&) override {
    (*cur_)[name] = v;
  }

 private:
  ordered_json* cur_ = &root;
};

std::string joinAllowed(const std::vector<std::string>& allowed) {
  std::string s;
  for (size_t i = 0; i < allowed.size(); ++i) s += (i ? ", " : "") + allowed[i];
  return s;
}

// Checks and parses one value given as JSON; shared by the file reader and "path=value".
class ValueChecker {
 public:
  std::string error;
  bool number(const std::string& path, const ordered_json& j, double& v, double lo, double hi) {
    if (!j.is_number()) return fail(path + ": expected a number");
    double x = j.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi)
      return fail(path + ": " + formatNumber(x) + " is outside [" + formatNumber(lo) + ", " +
                  formatNumber(hi) + "]");
    v = x;
    return true;
  }
  bool integer(const std::string& path, const ordered_json& j, int& v, int lo, int hi) {
    if (!j.is_number_integer()) return fail(path + ": expected an integer");
    long long x = j.get<long long>();
    if (x < lo || x > hi)
      return fail(path + ": " + std::to_string(x) + " is outside [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
    v = static_cast<int>(x);
    return true;
  }
  bool seed(const std::string& path, const ordered_json& j, uint64_t& v) {
    if (!j.is_number_unsigned()) return fail(path + ": expected a non-negative integer");
    v = j.get<uint64_t>();
    return true;
  }
  bool flag(const std::string& path, const ordered_json& j, bool& v) {
    if (!j.is_boolean()) return fail(path + ": expected true or false");
    v = j.get<bool>();
    return true;
  }
  bool choice(const std::string& path, const ordered_json& j, std::string& v,
              const std::vector<std::string>& allowed) {
    if (!j.is_string()) return fail(path + ": expected a string");
    std::string s = j.get<std::string>();
    if (allowed.empty()) {  // free text (e.g. a path)
      v = s;
      return true;
    }
    for (const auto& a : allowed)
      if (a == s) {
        v = s;
        return true;
      }
    return fail(path + ": '" + s + "' is not one of " + joinAllowed(allowed));
  }

 private:
  bool fail(const std::string& e) {
    if (error.empty()) error = e;
    return false;
  }
};

// Reads fields from a JSON object; rejects unknown keys.
class JsonReader : public ConfigVisitor {
 public:
  JsonReader(const ordered_json& root, std::string source) : source_(std::move(source)) {
    stack_.push_back({&root, "", {}});
  }
  std::string error() const { return check_.error.empty() ? "" : source_ + ": " + check_.error; }
  void finish() { checkUnknown(); }

  void section(const char* name, const std::function<void()>& body) override {
    const ordered_json* j = find(name);
    if (!j) return;
    std::string p = path(name);
    if (!j->is_object()) {
      badType(p, "an object");
      return;
    }
    stack_.push_back({j, p, {}});
    body();
    checkUnknown();
    stack_.pop_back();
  }
  void number(const char* name, double& v, double lo, double hi) override {
    if (const ordered_json* j = find(name)) check_.number(path(name), *j, v, lo, hi);
  }
  void integer(const char* name, int& v, int lo, int hi) override {
    if (const ordered_json* j = find(name)) check_.integer(path(name), *j, v, lo, hi);
  }
  void seed(const char* name, uint64_t& v) override {
    if (const ordered_json* j = find(name)) check_.seed(path(name), *j, v);
  }
  void flag(const char* name, bool& v) override {
    if (const ordered_json* j = find(name)) check_.flag(path(name), *j, v);
  }
  void choice(const char* name, std::string& v, const std::vector<std::string>& allowed) override {
    if (const ordered_json* j = find(name)) check_.choice(path(name), *j, v, allowed);
  }

 private:
  struct Level {
    const ordered_json* json;
    std::string path;
    std::set<std::string> seen;
  };
  const ordered_json* find(const char* name) {
    Level& l = stack_.back();
    l.seen.insert(name);
    auto it = l.json->find(name);
    return it == l.json->end() ? nullptr : &*it;
  }
  std::string path(const char* name) const {
    const std::string& p = stack_.back().path;
    return p.empty() ? name : p + "." + name;
  }
  void badType(const std::string& p, const char* what) {
    if (check_.error.empty()) check_.error = p + ": expected " + what;
  }
  void checkUnknown() {
    Level& l = stack_.back();
    for (auto it = l.json->begin(); it != l.json->end(); ++it)
      if (!l.seen.count(it.key()) && check_.error.empty())
        check_.error = (l.path.empty() ? it.key() : l.path + "." + it.key()) + ": unknown key";
  }
  std::string source_;
  std::vector<Level> stack_;
  ValueChecker check_;
};

// Sets the one field whose path matches; the value is parsed as JSON, or taken as a string.
class FieldSetter : public ConfigVisitor {
 public:
  FieldSetter(std::string target, const std::string& value) : target_(std::move(target)) {
    value_ = ordered_json::parse(value, nullptr, false);
    if (value_.is_discarded()) value_ = value;
  }
  bool found = false;
  ValueChecker check;
  void section(const char* name, const std::function<void()>& body) override {
    std::string saved = prefix_;
    prefix_ += std::string(name) + ".";
    body();
    prefix_ = saved;
  }
  void number(const char* name, double& v, double lo, double hi) override {
    if (match(name)) check.number(target_, value_, v, lo, hi);
  }
  void integer(const char* name, int& v, int lo, int hi) override {
    if (match(name)) check.integer(target_, value_, v, lo, hi);
  }
  void seed(const char* name, uint64_t& v) override {
    if (match(name)) check.seed(target_, value_, v);
  }
  void flag(const char* name, bool& v) override {
    if (match(name)) check.flag(target_, value_, v);
  }
  void choice(const char* name, std::string& v, const std::vector<std::string>& allowed) override {
    if (match(name)) check.choice(target_, value_, v, allowed);
  }

 private:
  bool match(const char* name) {
    if (prefix_ + name != target_) return false;
    found = true;
    return true;
  }
  std::string target_;
  std::string prefix_;
  ordered_json value_;
};

// Lists "path = value" lines.
class Describer : public ConfigVisitor {
 public:
  std::string out;
  void section(const char* name, const std::function<void()>& body) override {
    std::string saved = prefix_;
    prefix_ += std::string(name) + ".";
    body();
    prefix_ = saved;
  }
  void number(const char* name, double& v, double lo, double hi) override {
    line(name, formatNumber(v), "[" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
  }
  void integer(const char* name, int& v, int lo, int hi) override {
    line(name, std::to_string(v), "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  void seed(const char* name, uint64_t& v) override { line(name, std::to_string(v), "seed"); }
  void flag(const char* name, bool& v) override { line(name, v ? "true" : "false", "bool"); }
  void choice(const char* name, std::string& v, const std::vector<std::string>& allowed) override {
    line(name, "\"" + v + "\"", allowed.empty() ? "text" : joinAllowed(allowed));
  }

 private:
  void line(const char* name, const std::string& value, const std::string& range) {
    out += prefix_ + name + " = " + value + "   (" + range + ")\n";
  }
  std::string prefix_;
};

}  // namespace

std::string configToJson(const TrainConfig& config) {
  TrainConfig copy = config;
  JsonWriter w;
  visitConfig(copy, w);
  return w.root.dump(2) + "\n";
}

bool configFromJson(const std::string& text, const std::string& source, TrainConfig& config,
                    std::string& error) {
  ordered_json root;
  try {
    root = ordered_json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for numbers beyond double (e.g. 1e400).
    error = source + ": not valid JSON (" + e.what() + ")";
    return false;
  }
  if (!root.is_object()) {
    error = source + ": expected a JSON object";
    return false;
  }
  TrainConfig tmp = config;
  JsonReader r(root, source);
  visitConfig(tmp, r);
  r.finish();
  error = r.error();
  if (!error.empty()) return false;
  config = tmp;
  return true;
}

bool setConfigValue(TrainConfig& config, const std::string& path, const std::string& value,
                    std::string& error) {
  TrainConfig tmp = config;
  FieldSetter s(path, value);
  visitConfig(tmp, s);
  if (!s.found) {
    error = "no configuration field '" + path + "' (see --help-config for the list)";
    return false;
  }
  if (!s.check.error.empty()) {
    error = s.check.error;
    return false;
  }
  config = tmp;
  return true;
}

bool setConfigField(TrainConfig& config, const std::string& assignment, std::string& error) {
  size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    error = "--set: expected PATH=VALUE, got '" + assignment + "'";
    return false;
  }
  if (setConfigValue(config, assignment.substr(0, eq), assignment.substr(eq + 1), error))
    return true;
  error = "--set: " + error;
  return false;
}

std::string describeConfig(const TrainConfig& config) {
  TrainConfig copy = config;
  Describer d;
  visitConfig(copy, d);
  return d.out;
}

}  // namespace lab
