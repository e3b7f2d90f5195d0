#pragma once
// Progress and cancellation for long operations, free of Qt (STYLE.md: CCCoreLib's
// GenericProgressCallback, without the processEvents loop). The CLI draws a bar on stderr; the
// GUI forwards to a progress bar through a queued signal. Implementations must be thread-safe:
// parallel loops report from worker threads.

#include <atomic>
#include <cstddef>
#include <string>
#include <string_view>

namespace sw {

class Progress {
 public:
  virtual ~Progress() = default;
  // fraction in [0, 1] of the current stage.
  virtual void update(std::string_view stage, double fraction) = 0;
  virtual bool isCancelRequested() const { return false; }
  // Throws Cancelled when a cancel was requested; call between units of work.
  void checkCancel() const;
};

// Does nothing; the default when a caller passes no progress.
class NullProgress final : public Progress {
 public:
  void update(std::string_view, double) override {}
  static NullProgress& instance();
};

// Forwards cancellation to `inner` but none of the updates: for work that runs beside other work
// that reports to `inner`.
class QuietProgress final : public Progress {
 public:
  explicit QuietProgress(const Progress& inner) : inner_(inner) {}
  void update(std::string_view, double) override {}
  bool isCancelRequested() const override { return inner_.isCancelRequested(); }

 private:
  const Progress& inner_;
};

// Counts finished units of work from any thread and reports each whole percent once.
class ProgressCounter {
 public:
  ProgressCounter(Progress& progress, std::string stage, std::size_t total);
  void add(std::size_t done = 1);

 private:
  Progress& progress_;
  std::string stage_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  std::atomic<int> last_percent_{-1};
};

}  // namespace sw
