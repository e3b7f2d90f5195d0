#pragma once
// Where job work runs: a TBB arena whose threads run at a lower CPU priority than the GUI
// thread (nice +10 on Linux). Fusion keeps every core busy; without this the GUI thread waits
// for its time slice behind the workers, and on a loaded 2-core machine the event loop stalls
// for more than 100 ms (tests/ui/test_jobs.cpp at a load of 8 to 10: stalls up to 170 ms
// without, at most 22 ms in six runs with it). The arena uses all cores: the priority decides
// who waits, not how many threads work. Kept free of TBB and Qt headers (TBB's event::emit()
// and Qt's `emit` macro do not mix).

#include <functional>
#include <memory>

namespace sw::ui {

class BackgroundArena {
 public:
  BackgroundArena();
  ~BackgroundArena();
  BackgroundArena(const BackgroundArena&) = delete;
  BackgroundArena& operator=(const BackgroundArena&) = delete;

  // Runs `work` in the arena on the calling thread; parallel loops inside it use the arena's
  // workers. Exceptions propagate to the caller.
  void execute(const std::function<void()>& work);

  // Lowers the calling thread's CPU priority. A thread cannot raise it again without
  // privileges, so this is only for threads that do background work from then on (TBB's
  // workers serve background jobs in the app; the GUI thread never joins this arena).
  static void lowerCurrentThreadPriority();

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace sw::ui
