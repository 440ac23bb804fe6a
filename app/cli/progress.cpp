#include "app/cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace cli {

Progress::Progress(bool enabled, long total)
    : enabled_(enabled), total_(total), last_(std::chrono::steady_clock::now()) {}

bool Progress::isTerminal() { return isatty(STDERR_FILENO) != 0; }

void Progress::update(long done, const std::string& info) {
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  if (drawn_ && done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  drawn_ = true;
  constexpr int kWidth = 30;
  double frac = total_ > 0 ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  int fill = static_cast<int>(frac * kWidth);
  std::string bar(static_cast<size_t>(fill), '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r[%s] %ld/%ld %s\033[K", bar.c_str(), done, total_, info.c_str());
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_ || !drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
}

}  // namespace cli
