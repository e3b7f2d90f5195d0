#include "ui/jobs/BackgroundArena.h"

#include <tbb/task_arena.h>
#include <tbb/task_scheduler_observer.h>

#if defined(__linux__)
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace sw::ui {
namespace {

// The nice value QThread::LowPriority would mean if Qt mapped it on Linux (it does not for the
// default scheduling policy).
constexpr int kBackgroundNice = 10;

// Lowers each thread that enters the arena; TBB calls it on the thread itself.
class LowerPriorityObserver final : public tbb::task_scheduler_observer {
 public:
  explicit LowerPriorityObserver(tbb::task_arena& arena) : tbb::task_scheduler_observer(arena) {
    observe(true);
  }
  ~LowerPriorityObserver() override { observe(false); }
  void on_scheduler_entry(bool /*is_worker*/) override {
    BackgroundArena::lowerCurrentThreadPriority();
  }
};

}  // namespace

struct BackgroundArena::Impl {
  tbb::task_arena arena;
  LowerPriorityObserver observer{arena};
};

BackgroundArena::BackgroundArena() : m_impl(std::make_unique<Impl>()) {}

BackgroundArena::~BackgroundArena() = default;

void BackgroundArena::execute(const std::function<void()>& work) {
  m_impl->arena.execute([&] { work(); });
}

void BackgroundArena::lowerCurrentThreadPriority() {
#if defined(__linux__)
  // On Linux the nice value belongs to the thread (PRIO_PROCESS with a thread id).
  const auto tid = static_cast<id_t>(::gettid());
  const int current = ::getpriority(PRIO_PROCESS, tid);
  if (current < kBackgroundNice) ::setpriority(PRIO_PROCESS, tid, kBackgroundNice);
#endif
}

}  // namespace sw::ui
