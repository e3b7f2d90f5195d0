#pragma once
// Runs long core work (fusion, alignment, detection, loading) off the GUI thread.
//
// Jobs are queued and run one at a time, in the order they were started, each on a fresh worker
// thread at background CPU priority (BackgroundArena: the GUI thread wins the cores). The work gets
// a sw::Progress that is safe to call from any thread (TBB loops report from their workers):
// updates are made monotone within a stage, throttled to about 30 per second and delivered to the
// GUI thread by queued signals. Exceptions never leave the worker: sw::Cancelled ends a job as
// cancelled(), any std::exception as failed(title, e.what()) (an InputError's message names the
// file and the problem), anything else as failed("unknown error"). A job that needs to hand a
// result back uses startWithResult(); its callback runs on the GUI thread, and only when the job
// succeeded.
//
// Destroying the runner while a job runs requests a cancel and waits for the work to return
// (core work checks for a cancel between units of work, so that is quick); queued jobs are
// dropped. Nothing else ever blocks the GUI thread.

#include <QObject>
#include <QPointer>
#include <QString>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>

#include "core/util/Progress.h"

class QThread;

namespace sw::ui {

class BackgroundArena;
class JobProgress;

class JobRunner : public QObject {
  Q_OBJECT

 public:
  using JobId = quint64;
  using Work = std::function<void(Progress&)>;

  explicit JobRunner(QObject* parent = nullptr);
  ~JobRunner() override;

  // Queues `work`; it starts at once when nothing runs. Returns an id (never 0).
  JobId start(const QString& title, Work work);

  // Runs `work` (T work(Progress&)) on the worker, then `on_done(T)` on the GUI thread if the
  // job succeeded and `context` (when given) still exists. An exception thrown by `on_done`
  // turns the job into failed().
  template <class F, class Done>
  JobId startWithResult(const QString& title, F&& work, QObject* context, Done&& on_done);
  template <class F, class Done>
  JobId startWithResult(const QString& title, F&& work, Done&& on_done) {
    return startWithResult(title, std::forward<F>(work), nullptr, std::forward<Done>(on_done));
  }

  // Asks the running job to stop and drops the queued ones (each reports cancelled()). Returns
  // at once; the running job reports cancelled() when its work has noticed.
  void cancel();

  // A job runs or waits.
  bool isBusy() const { return m_busy; }
  int queuedCount() const { return static_cast<int>(m_queue.size()); }
  QString currentTitle() const;
  JobId currentId() const;

  // Runs a local event loop until no job is running or queued, or `timeout_ms` passes. For tests
  // and scripted screenshots; the GUI stays live while it waits. Returns whether it is idle.
  bool waitForIdle(int timeout_ms);

  // Minimum time between two progress signals, milliseconds (default 33: about 30 per second).
  void setProgressInterval(int ms) { m_progress_interval_ms = ms; }

 Q_SIGNALS:
  void started(const QString& title);
  // `stage` is translated for display when it is one of core's known stages; fraction in [0, 1].
  void progress(const QString& stage, double fraction);
  void finished(const QString& title, double seconds);
  void cancelled(const QString& title);
  void failed(const QString& title, const QString& message);
  // No job running and none queued any more.
  void idle();
  void busyChanged(bool busy);

 private:
  enum class Outcome { Finished, Cancelled, Failed, UnknownError };
  struct Job {
    JobId id = 0;
    QString title;
    Work work;
    std::function<void()> on_success;  // GUI thread
    // Written by the worker, read on the GUI thread after the thread finished.
    Outcome outcome = Outcome::Finished;
    QString message;
    double seconds = 0;
  };

  JobId enqueue(const QString& title, Work work, std::function<void()> on_success);
  void startNext();
  void onThreadFinished();
  void setBusy(bool busy);
  void becomeIdle();
  void deliverProgress(JobId id, const QString& stage, double fraction);
  void flushProgress(JobId id);

  std::deque<std::unique_ptr<Job>> m_queue;
  std::unique_ptr<Job> m_running;
  std::unique_ptr<JobProgress> m_progress;
  std::unique_ptr<BackgroundArena> m_arena;
  QThread* m_thread = nullptr;
  JobId m_next_id = 1;
  bool m_busy = false;
  bool m_in_completion = false;  // inside onThreadFinished
  int m_progress_interval_ms = 33;

  friend class JobProgress;
};

template <class F, class Done>
JobRunner::JobId JobRunner::startWithResult(const QString& title, F&& work, QObject* context,
                                            Done&& on_done) {
  using T = std::decay_t<std::invoke_result_t<F&, Progress&>>;
  static_assert(!std::is_void_v<T>, "use start() for work without a result");
  // The worker writes the slot before its thread finishes; the GUI thread reads it after.
  auto slot = std::make_shared<std::optional<T>>();
  Work wrapped = [slot, w = std::forward<F>(work)](Progress& p) mutable { slot->emplace(w(p)); };
  const bool has_context = context != nullptr;
  std::function<void()> deliver = [slot, has_context, guard = QPointer<QObject>(context),
                                   done = std::forward<Done>(on_done)]() mutable {
    if (has_context && guard.isNull()) return;
    done(std::move(**slot));
  };
  return enqueue(title, std::move(wrapped), std::move(deliver));
}

}  // namespace sw::ui
