#include "core/cli/ConsoleProgress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace sw::cli {

ConsoleProgress::ConsoleProgress(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1) {}

ConsoleProgress::~ConsoleProgress() {
  finish();
}

void ConsoleProgress::update(std::string_view stage, double fraction) {
  if (quiet_) return;
  const std::lock_guard lock(mutex_);
  fraction = std::clamp(fraction, 0.0, 1.0);
  if (stage != stage_) {
    if (bar_open_) std::fputc('\n', stderr);
    bar_open_ = false;
    stage_ = stage;
    last_step_ = -1;
  }
  if (tty_) {
    const int percent = static_cast<int>(fraction * 100.0);
    if (percent == last_step_) return;
    last_step_ = percent;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r%-24.24s [%s] %3d%%", stage_.c_str(), bar.c_str(), percent);
    bar_open_ = true;
  } else {
    const int step = static_cast<int>(fraction * 10.0);  // every 10 %
    if (step == last_step_) return;
    last_step_ = step;
    std::fprintf(stderr, "%s: %d%%\n", stage_.c_str(), step * 10);
  }
  std::fflush(stderr);
}

void ConsoleProgress::finish() {
  const std::lock_guard lock(mutex_);
  if (bar_open_) std::fputc('\n', stderr);
  bar_open_ = false;
}

}  // namespace sw::cli
