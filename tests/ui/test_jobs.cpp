// The background-job machinery (issue 6, "Background jobs"): progress from worker threads
// arrives monotone and throttled on the GUI thread, cancel and errors end a job readably, the
// runner survives being destroyed mid-job, and the GUI event loop does not stall while a real
// fusion runs.

#include <tbb/parallel_for.h>

#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QThread>
#include <QtTest>
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <sys/resource.h>
#include <unistd.h>
#endif

#include "core/campaign/Campaign.h"
#include "core/sim/Presets.h"
#include "core/sim/Simulator.h"
#include "core/tsd/Fusion.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"
#include "ui/jobs/EventLoopMonitor.h"
#include "ui/jobs/JobErrorDialog.h"
#include "ui/jobs/JobProgressWidget.h"
#include "ui/jobs/JobRunner.h"

using sw::ui::EventLoopMonitor;
using sw::ui::JobProgressWidget;
using sw::ui::JobRunner;

namespace {

struct ProgressRecord {
  QString stage;
  double fraction = 0;
  bool on_gui_thread = false;
};

// Spins for `us` microseconds of CPU: a stand-in for a unit of real work.
void burn(int us) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::microseconds(us);
  volatile double x = 1;
  while (std::chrono::steady_clock::now() < end)
    x = x * 1.0000001 + 1e-9;
}

// Saves a widget's picture when SHAFTWATCH_SCREENSHOT_DIR is set (for looking at it by eye).
void screenshot(QWidget& w, const char* name) {
  const QByteArray dir = qgetenv("SHAFTWATCH_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  QVERIFY(
      w.grab().save(QString::fromLocal8Bit(dir) + QLatin1Char('/') + QString::fromLatin1(name)));
}

}  // namespace

class TestJobs : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    // 6 m of the demo shaft without changes: a fusion of about a second, the size of a job an
    // inspector waits for.
    m_dir = std::make_unique<sw::test::TempDir>();
    sw::sim::SimConfig config = sw::sim::presetConfig("demo", 3);
    config.shaft_length_m = 6;
    config.changes.clear();
    QElapsedTimer clock;
    clock.start();
    sw::sim::simulate(config, m_dir->path() / "sim");
    qInfo("simulated %.0f m in %lld ms", config.shaft_length_m, clock.elapsed());
    m_campaign = sw::loadCampaign(m_dir->path() / "sim" / "reference");
    QVERIFY(!m_campaign->frames.empty());
  }
  void cleanupTestCase() { m_dir.reset(); }

  void progressFromATbbLoopArrivesMonotoneOnTheGuiThread() {
    JobRunner runner;
    std::vector<ProgressRecord> seen;
    QThread* gui = QThread::currentThread();
    connect(&runner, &JobRunner::progress, this, [&](const QString& stage, double fraction) {
      seen.push_back({stage, fraction, QThread::currentThread() == gui});
    });
    QSignalSpy finished(&runner, &JobRunner::finished);
    constexpr int kUnits = 4000;
    runner.start(QStringLiteral("Counting"), [](sw::Progress& p) {
      sw::ProgressCounter counter(p, "reading frames", kUnits);
      tbb::parallel_for(0, kUnits, [&](int) {
        burn(150);
        counter.add();
      });
    });
    QVERIFY(runner.waitForIdle(30000));
    QCOMPARE(finished.count(), 1);
    const double seconds = finished.at(0).at(1).toDouble();

    QVERIFY2(seen.size() >= 3, qPrintable(QString::number(seen.size())));
    for (std::size_t i = 0; i < seen.size(); ++i) {
      QVERIFY(seen[i].on_gui_thread);
      // Core's stage name arrives as shown to the user.
      QCOMPARE(seen[i].stage, QStringLiteral("Reading frames"));
      if (i > 0) QVERIFY2(seen[i].fraction >= seen[i - 1].fraction, qPrintable(QString::number(i)));
    }
    QCOMPARE(seen.front().fraction, 0.0);
    QCOMPARE(seen.back().fraction, 1.0);  // the throttled last report is flushed
    // ProgressCounter reports each of 100 percents; the runner passes about 30 per second.
    const double allowed = seconds * 30 + 3;
    qInfo("%zu progress signals in %.2f s (ProgressCounter made up to 101)", seen.size(), seconds);
    QVERIFY2(static_cast<double>(seen.size()) <= allowed,
             qPrintable(QStringLiteral("%1 signals in %2 s").arg(seen.size()).arg(seconds)));
  }

  void aFloodOfUpdatesIsThrottled() {
    JobRunner runner;
    int signals_seen = 0;
    connect(&runner, &JobRunner::progress, this, [&](const QString&, double) { ++signals_seen; });
    QSignalSpy finished(&runner, &JobRunner::finished);
    runner.start(QStringLiteral("Flood"), [](sw::Progress& p) {
      const auto t0 = std::chrono::steady_clock::now();
      int i = 0;
      while (std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(400))
        p.update("fusing", 1e-7 * ++i);
    });
    QVERIFY(runner.waitForIdle(10000));
    QCOMPARE(finished.count(), 1);
    qInfo("%d progress signals from 400 ms of updates", signals_seen);
    // 400 ms at one signal per 33 ms: 13, plus the first and the flush.
    QVERIFY2(signals_seen >= 5 && signals_seen <= 16, qPrintable(QString::number(signals_seen)));
  }

  void cancelEndsACooperativeJobAsCancelled() {
    JobRunner runner;
    QSignalSpy cancelled(&runner, &JobRunner::cancelled);
    QSignalSpy finished(&runner, &JobRunner::finished);
    QSignalSpy failed(&runner, &JobRunner::failed);
    std::atomic<bool> running{false};
    runner.start(QStringLiteral("Endless"), [&](sw::Progress& p) {
      running = true;
      // Bounded so that a broken cancel fails the test instead of hanging it.
      for (int i = 0; i < 20000; ++i) {
        p.checkCancel();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
    QTRY_VERIFY(running.load());
    QVERIFY(runner.isBusy());
    QElapsedTimer clock;
    clock.start();
    runner.cancel();
    QVERIFY(cancelled.wait(5000));  // returns as the signal arrives
    qInfo("cancelled %lld ms after cancel()", clock.elapsed());
    QVERIFY(clock.elapsed() < 500);
    QCOMPARE(cancelled.at(0).at(0).toString(), QStringLiteral("Endless"));
    QCOMPARE(finished.count(), 0);
    QCOMPARE(failed.count(), 0);
    QVERIFY(!runner.isBusy());
  }

  void cancelDropsTheQueuedJobs() {
    JobRunner runner;
    QStringList order;
    connect(&runner, &JobRunner::started, this, [&](const QString& t) { order << t; });
    QSignalSpy cancelled(&runner, &JobRunner::cancelled);
    QSignalSpy idle(&runner, &JobRunner::idle);
    bool ran_second = false;
    runner.start(QStringLiteral("first"), [](sw::Progress& p) {
      for (int i = 0; i < 20000; ++i) {
        p.checkCancel();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
    runner.start(QStringLiteral("second"), [&](sw::Progress&) { ran_second = true; });
    QCOMPARE(runner.queuedCount(), 1);
    runner.cancel();
    QVERIFY(runner.waitForIdle(5000));
    QCOMPARE(order, QStringList{QStringLiteral("first")});
    QVERIFY(!ran_second);
    QCOMPARE(cancelled.count(), 2);
    QCOMPARE(cancelled.at(0).at(0).toString(), QStringLiteral("second"));  // dropped at once
    QCOMPARE(cancelled.at(1).at(0).toString(), QStringLiteral("first"));
    QCOMPARE(idle.count(), 1);
  }

  void jobsRunOneAtATimeInOrder() {
    JobRunner runner;
    QStringList events;
    connect(&runner, &JobRunner::started, this,
            [&](const QString& t) { events << t + QStringLiteral(" started"); });
    connect(&runner, &JobRunner::finished, this,
            [&](const QString& t, double) { events << t + QStringLiteral(" finished"); });
    std::atomic<int> concurrent{0}, most{0};
    auto work = [&](sw::Progress&) {
      most = std::max(most.load(), ++concurrent);
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      --concurrent;
    };
    runner.start(QStringLiteral("a"), work);
    runner.start(QStringLiteral("b"), work);
    runner.start(QStringLiteral("c"), work);
    QVERIFY(runner.waitForIdle(10000));
    QCOMPARE(most.load(), 1);
    QCOMPARE(events, (QStringList{QStringLiteral("a started"), QStringLiteral("a finished"),
                                  QStringLiteral("b started"), QStringLiteral("b finished"),
                                  QStringLiteral("c started"), QStringLiteral("c finished")}));
  }

  void anInputErrorFailsWithTheFileAndTheProblem() {
    JobRunner runner;
    QSignalSpy failed(&runner, &JobRunner::failed);
    runner.start(QStringLiteral("Fusing the reference"), [](sw::Progress&) {
      throw sw::InputError("reference/frames/000012.ply", sw::InputLocation::atLine(14),
                           "expected 3 numbers, found \"x\"");
    });
    QVERIFY(runner.waitForIdle(5000));
    QCOMPARE(failed.count(), 1);
    QCOMPARE(failed.at(0).at(0).toString(), QStringLiteral("Fusing the reference"));
    const QString message = failed.at(0).at(1).toString();
    QVERIFY2(message.contains(QStringLiteral("reference/frames/000012.ply")), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("line 14")), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("expected 3 numbers")), qPrintable(message));

    // The dialog the app shows for it names the file and the problem.
    QMessageBox* box = sw::ui::showJobError(nullptr, failed.at(0).at(0).toString(), message);
    QVERIFY(box->isVisible());
    QVERIFY(box->text().contains(QStringLiteral("Fusing the reference")));
    QString shown = box->informativeText();
    shown.remove(QChar(0x200b));
    QCOMPARE(shown, message);
    QVERIFY(box->detailedText().isEmpty());  // short: all of it in the box
    screenshot(*box, "job-error.png");
    box->close();
  }

  void aLongErrorMessageGoesToTheDetails() {
    QString message =
        QStringLiteral("/data/mine/shaft2/2026-05/current/frames/000345.ply: byte 1034: ");
    for (int i = 0; i < 60; ++i)
      message += QStringLiteral("the header declares more vertices ");
    QMessageBox* box = sw::ui::showJobError(nullptr, QStringLiteral("Loading"), message);
    QCOMPARE(box->detailedText(), message);
    QVERIFY(box->informativeText().size() < 480);
    QVERIFY(box->informativeText().contains(QStringLiteral("000345.ply")));
    screenshot(*box, "job-error-long.png");
    box->close();
  }

  void aFailedJobOpensTheErrorBox() {
    JobRunner runner;
    QWidget window;
    window.resize(800, 500);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    sw::ui::showJobErrorsFrom(&runner, &window);
    runner.start(QStringLiteral("Opening the campaign"), [](sw::Progress&) {
      throw sw::InputError("survey/campaign.json", sw::InputLocation::atKey("frames[3].file"),
                           "the file frames/000003.ply does not exist");
    });
    QVERIFY(runner.waitForIdle(5000));
    QTRY_VERIFY(window.findChild<QMessageBox*>() != nullptr);
    auto* box = window.findChild<QMessageBox*>();
    QVERIFY(box->isVisible());
    QString shown = box->informativeText();
    shown.remove(QChar(0x200b));
    QCOMPARE(shown, QStringLiteral("survey/campaign.json: frames[3].file: the file "
                                   "frames/000003.ply does not exist"));
    box->close();
  }

  void aStandardExceptionFails() {
    JobRunner runner;
    QSignalSpy failed(&runner, &JobRunner::failed);
    runner.start(QStringLiteral("Aligning"), [](sw::Progress&) {
      throw std::runtime_error("no frame of current overlaps reference");
    });
    QVERIFY(runner.waitForIdle(5000));
    QCOMPARE(failed.count(), 1);
    QCOMPARE(failed.at(0).at(1).toString(),
             QStringLiteral("no frame of current overlaps reference"));
  }

  void aNonStandardExceptionFailsAsUnknownError() {
    JobRunner runner;
    QSignalSpy failed(&runner, &JobRunner::failed);
    QSignalSpy idle(&runner, &JobRunner::idle);
    runner.start(QStringLiteral("Odd"), [](sw::Progress&) { throw 42; });
    QVERIFY(runner.waitForIdle(5000));
    QCOMPARE(failed.count(), 1);
    QCOMPARE(failed.at(0).at(1).toString(), QStringLiteral("unknown error"));
    QCOMPARE(idle.count(), 1);
    // The runner goes on working.
    QSignalSpy finished(&runner, &JobRunner::finished);
    runner.start(QStringLiteral("Next"), [](sw::Progress&) {});
    QVERIFY(runner.waitForIdle(5000));
    QCOMPARE(finished.count(), 1);
  }

  void aResultIsHandedBackOnTheGuiThread() {
    JobRunner runner;
    QThread* gui = QThread::currentThread();
    QStringList events;
    std::optional<std::vector<int>> result;
    bool on_gui = false;
    connect(&runner, &JobRunner::finished, this,
            [&](const QString&, double) { events << QStringLiteral("finished"); });
    runner.startWithResult(
        QStringLiteral("Squares"),
        [gui](sw::Progress&) {
          Q_ASSERT(QThread::currentThread() != gui);
          std::vector<int> v(1000);
          tbb::parallel_for(0, 1000, [&](int i) { v[static_cast<std::size_t>(i)] = i * i; });
          return std::make_unique<std::vector<int>>(std::move(v));  // move-only is fine
        },
        [&](std::unique_ptr<std::vector<int>> v) {
          on_gui = QThread::currentThread() == gui;
          result = std::move(*v);
          events << QStringLiteral("result");
        });
    QVERIFY(runner.waitForIdle(5000));
    QVERIFY(result.has_value());
    QCOMPARE(result->size(), std::size_t{1000});
    QCOMPARE(result->at(999), 999 * 999);
    QVERIFY(on_gui);
    QCOMPARE(events, (QStringList{QStringLiteral("result"), QStringLiteral("finished")}));
  }

  void aResultForADeletedReceiverIsDropped() {
    JobRunner runner;
    auto receiver = std::make_unique<QObject>();
    bool delivered = false;
    QSignalSpy finished(&runner, &JobRunner::finished);
    std::atomic<bool> go{false};
    runner.startWithResult(
        QStringLiteral("Late"),
        [&](sw::Progress&) {
          while (!go)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
          return 7;
        },
        receiver.get(), [&](int) { delivered = true; });
    receiver.reset();
    go = true;
    QVERIFY(runner.waitForIdle(5000));
    QVERIFY(!delivered);
    QCOMPARE(finished.count(), 1);
  }

  void aThrowingResultCallbackFails() {
    JobRunner runner;
    QSignalSpy failed(&runner, &JobRunner::failed);
    runner.startWithResult(
        QStringLiteral("Show"), [](sw::Progress&) { return 1; },
        [](int) { throw sw::InputError("out/changes.json", "not a changes file"); });
    QVERIFY(runner.waitForIdle(5000));
    QCOMPARE(failed.count(), 1);
    QVERIFY(failed.at(0).at(1).toString().contains(QStringLiteral("out/changes.json")));
  }

  void destroyingTheRunnerDuringAJobNeitherCrashesNorHangs() {
    std::atomic<bool> running{false}, noticed{false};
    auto runner = std::make_unique<JobRunner>();
    runner->start(QStringLiteral("Long"), [&](sw::Progress& p) {
      running = true;
      try {
        for (int i = 0; i < 20000; ++i) {
          p.update("fusing", i / 20000.0);  // posts to a runner that is going away
          p.checkCancel();
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
      } catch (const sw::Cancelled&) {
        noticed = true;
        throw;
      }
    });
    std::atomic<bool> ran_queued{false};
    runner->start(QStringLiteral("Queued"), [&](sw::Progress&) { ran_queued = true; });
    QTRY_VERIFY(running.load());
    QTest::qWait(50);  // let progress events queue up
    QElapsedTimer clock;
    clock.start();
    runner.reset();
    qInfo("runner destroyed in %lld ms", clock.elapsed());
    QVERIFY(clock.elapsed() < 1000);
    QVERIFY(noticed.load());
    QVERIFY(!ran_queued.load());
    QTest::qWait(50);  // queued events for the dead runner are dropped, not delivered
  }

  void theWorkRunsBelowTheGuiThreadsPriority() {
#if defined(__linux__)
    const int gui_nice = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
    JobRunner runner;
    std::atomic<int> job_nice{-100}, highest_worker_nice_seen{100};
    runner.start(QStringLiteral("Nice"), [&](sw::Progress&) {
      job_nice = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
      tbb::parallel_for(0, 64, [&](int) {
        burn(2000);
        const int n = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
        int seen = highest_worker_nice_seen.load();
        while (n < seen && !highest_worker_nice_seen.compare_exchange_weak(seen, n)) {
        }
      });
    });
    QVERIFY(runner.waitForIdle(10000));
    QCOMPARE(job_nice.load(), 10);
    QCOMPARE(highest_worker_nice_seen.load(), 10);  // TBB's workers in the arena too
    QCOMPARE(getpriority(PRIO_PROCESS, static_cast<id_t>(gettid())), gui_nice);
#else
    QSKIP("thread priorities are checked on Linux");
#endif
  }

  void theMonitorSeesADeliberateStall() {
    // Proof that the monitor can fail: 300 ms of sleep on the GUI thread.
    EventLoopMonitor monitor;
    monitor.start();
    QTest::qWait(60);
    QThread::msleep(300);
    QTest::qWait(60);
    monitor.stop();
    qInfo("%s", qPrintable(monitor.summary()));
    QVERIFY2(monitor.maxStallMs() >= 250, qPrintable(monitor.summary()));
    QVERIFY(monitor.maxStallMs() < 400);
    QCOMPARE(monitor.stallsLongerThan(100), 1);
    QCOMPARE(monitor.histogram().back(), 1);  // the bucket above 250 ms
  }

  void theMonitorSeesAStallJustBeforeStop() {
    EventLoopMonitor monitor;
    monitor.start();
    QTest::qWait(30);
    QThread::msleep(200);
    monitor.stop();
    QVERIFY2(monitor.maxStallMs() >= 150, qPrintable(monitor.summary()));
  }

  void theGuiStaysResponsiveWhileARealFusionRuns() {
    JobRunner runner;
    EventLoopMonitor monitor;
    int progress_signals = 0;
    connect(&runner, &JobRunner::progress, this,
            [&](const QString&, double) { ++progress_signals; });
    std::optional<std::size_t> frames, blocks;
    double done_at = 0;
    const sw::Campaign campaign = *m_campaign;
    monitor.start();
    runner.startWithResult(
        QStringLiteral("Fusing the reference"),
        [campaign](sw::Progress& p) {
          // Fused again until the job has run half a second, so that the measurement means
          // something however fast fusion gets.
          const auto start = std::chrono::steady_clock::now();
          sw::FuseResult r = sw::fuseCampaign(campaign, sw::FuseConfig{}, p);
          while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(500))
            r = sw::fuseCampaign(campaign, sw::FuseConfig{}, p);
          return r;
        },
        [&](sw::FuseResult r) {
          done_at = monitor.elapsedMs();
          frames = r.frames;
          blocks = r.volume.blockCount();
        });
    QVERIFY(runner.waitForIdle(120000));
    monitor.stop();
    qInfo("result delivered at %.0f ms", done_at);
    qInfo("fused %zu frames into %zu blocks; %d progress signals; %s", frames.value_or(0),
          blocks.value_or(0), progress_signals, qPrintable(monitor.summary()));
    QCOMPARE(frames, std::optional<std::size_t>(campaign.frames.size()));
    QVERIFY(blocks.value_or(0) > 100);
    QVERIFY(progress_signals >= 2);
    // The job took long enough for the measurement to mean something.
    QVERIFY2(monitor.ticks() >= 30, qPrintable(monitor.summary()));
    QVERIFY2(monitor.maxStallMs() < 100, qPrintable(monitor.summary()));
  }

  void theProgressWidgetFollowsAJob() {
    JobRunner runner;
    // Where the app puts it: the status bar, beside a permanent label.
    QStatusBar bar;
    auto* widget_ptr = new JobProgressWidget(&bar);
    JobProgressWidget& widget = *widget_ptr;
    bar.addWidget(widget_ptr, 1);
    bar.addPermanentWidget(new QLabel(QStringLiteral("reference: loaded | current: loaded"), &bar));
    widget.setRunner(&runner);
    bar.resize(960, bar.sizeHint().height());
    bar.show();
    QVERIFY(QTest::qWaitForWindowExposed(&bar));
    QCOMPARE(widget.statusText(), QStringLiteral("Ready"));
    QCOMPARE(widget.progressPermille(), -1);
    QVERIFY(!widget.isCancelEnabled());
    screenshot(bar, "job-progress-idle.png");

    std::atomic<bool> release{false};
    runner.start(QStringLiteral("Fusing the reference"), [&](sw::Progress& p) {
      p.update("reading frames", 0.0);
      p.update("reading frames", 0.42);
      while (!release) {
        p.checkCancel();
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    });
    QTRY_COMPARE(widget.progressPermille(), 420);
    QCOMPARE(widget.statusText(), QStringLiteral("Fusing the reference: Reading frames"));
    QVERIFY(widget.isCancelEnabled());
    QTRY_COMPARE_WITH_TIMEOUT(widget.elapsedText(), QStringLiteral("0:01"), 3000);
    screenshot(bar, "job-progress-running.png");

    auto* cancel = widget.findChild<QPushButton*>(QStringLiteral("jobCancel"));
    QVERIFY(cancel != nullptr);
    QSignalSpy cancelled(&runner, &JobRunner::cancelled);
    QTest::mouseClick(cancel, Qt::LeftButton);
    QTRY_COMPARE(cancelled.count(), 1);
    QCOMPARE(widget.statusText(), QStringLiteral("Fusing the reference: cancelled"));
    QVERIFY(!widget.isCancelEnabled());
    QCOMPARE(widget.progressPermille(), -1);

    runner.start(QStringLiteral("Reading the volume"), [](sw::Progress&) {
      throw sw::InputError("volumes/current.swvol", "truncated after 12 blocks");
    });
    QVERIFY(runner.waitForIdle(5000));
    QCOMPARE(widget.statusText(), QStringLiteral("Reading the volume: failed (see the log)"));
    screenshot(bar, "job-progress-failed.png");
  }

 private:
  std::unique_ptr<sw::test::TempDir> m_dir;
  std::optional<sw::Campaign> m_campaign;
};

QTEST_MAIN(TestJobs)
#include "test_jobs.moc"
