#pragma once
// Progress on stderr: a redrawn bar when stderr is a terminal, plain lines (one per 10 %)
// otherwise, nothing with --quiet.

#include <mutex>
#include <string>

#include "core/util/Progress.h"

namespace sw::cli {

class ConsoleProgress final : public Progress {
 public:
  explicit ConsoleProgress(bool quiet);
  ~ConsoleProgress() override;
  void update(std::string_view stage, double fraction) override;
  // Ends a bar line so that following output starts on a fresh line.
  void finish();

 private:
  bool quiet_;
  bool tty_;
  std::mutex mutex_;
  std::string stage_;
  int last_step_ = -1;
  bool bar_open_ = false;
};

}  // namespace sw::cli
