// A one-line progress bar on a terminal: episode, success rate, actions/s. Silent otherwise.
#pragma once

#include <chrono>
#include <string>

namespace cli {

class Progress {
 public:
  /// `enabled` is usually "stderr is a terminal and not --quiet".
  Progress(bool enabled, long total);
  /// Redraws at most ~10 times a second.
  void update(long done, const std::string& info);
  /// Clears the line.
  void finish();
  /// True if stderr is a terminal.
  static bool isTerminal();

 private:
  bool enabled_;
  long total_;
  std::chrono::steady_clock::time_point last_;
  bool drawn_ = false;
};

}  // namespace cli
