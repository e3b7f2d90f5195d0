#include "core/util/Progress.h"

#include "core/util/Error.h"

namespace sw {

void Progress::checkCancel() const {
  if (isCancelRequested()) throw Cancelled();
}

NullProgress& NullProgress::instance() {
  static NullProgress null_progress;
  return null_progress;
}

ProgressCounter::ProgressCounter(Progress& progress, std::string stage, std::size_t total)
    : progress_(progress), stage_(std::move(stage)), total_(total == 0 ? 1 : total) {
  progress_.update(stage_, 0.0);
}

void ProgressCounter::add(std::size_t done) {
  const std::size_t now = done_.fetch_add(done) + done;
  const int percent = static_cast<int>(100 * now / total_);
  int last = last_percent_.load();
  while (percent > last) {
    if (last_percent_.compare_exchange_weak(last, percent)) {
      progress_.update(stage_, static_cast<double>(now) / static_cast<double>(total_));
      break;
    }
  }
}

}  // namespace sw
