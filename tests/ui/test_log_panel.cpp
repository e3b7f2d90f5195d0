// The log panel (issue 6, "A log panel"): messages from any thread, the level filter, the line
// cap, job messages, and the sink put back when the panel goes.

#include <QComboBox>
#include <QPlainTextEdit>
#include <QtTest>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/util/Error.h"
#include "core/util/Log.h"
#include "ui/jobs/JobRunner.h"
#include "ui/log/LogPanel.h"
#include "ui/log/ScopedLogSink.h"

using sw::LogLevel;
using sw::ui::LogPanel;

namespace {

// Collects what reaches it, from any thread.
struct Collector {
  std::mutex mutex;
  std::vector<std::string> lines;
  sw::LogSink sink() {
    return [this](LogLevel, std::string_view m) {
      const std::lock_guard lock(mutex);
      lines.emplace_back(m);
    };
  }
  std::size_t size() {
    const std::lock_guard lock(mutex);
    return lines.size();
  }
};

void screenshot(QWidget& w, const char* name) {
  const QByteArray dir = qgetenv("SHAFTWATCH_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  QVERIFY(
      w.grab().save(QString::fromLocal8Bit(dir) + QLatin1Char('/') + QString::fromLatin1(name)));
}

}  // namespace

class TestLogPanel : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void messagesFromOtherThreadsAppear() {
    LogPanel panel;
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([t] {
        for (int i = 0; i < 250; ++i)
          sw::logInfo("thread " + std::to_string(t) + " message " + std::to_string(i));
      });
    for (std::thread& t : threads)
      t.join();
    QTRY_COMPARE(panel.lineCount(), 1000);
    QCOMPARE(panel.visibleLineCount(), 1000);
    const QString text = panel.visibleText();
    QVERIFY(text.contains(QStringLiteral("thread 3 message 249")));
    QVERIFY(text.contains(QStringLiteral("thread 0 message 0")));
    // Each thread's messages keep their order.
    QVERIFY(text.indexOf(QStringLiteral("thread 2 message 10\n")) <
            text.indexOf(QStringLiteral("thread 2 message 11\n")));
  }

  void theLevelFilterHidesDebugLines() {
    LogPanel panel;
    sw::log(LogLevel::Debug, "voxel block 17 allocated");
    sw::log(LogLevel::Info, "fused 120 frames");
    sw::log(LogLevel::Warning, "frame 12 has no points");
    sw::log(LogLevel::Error, "cannot write volumes/reference.swvol");
    QTRY_COMPARE(panel.lineCount(), 4);
    QCOMPARE(panel.minimumLevel(), LogLevel::Info);  // the default hides debug
    QCOMPARE(panel.visibleLineCount(), 3);
    QVERIFY(!panel.visibleText().contains(QStringLiteral("voxel block")));
    QVERIFY(panel.visibleText().contains(QStringLiteral("Warning: frame 12 has no points")));
    QVERIFY(panel.visibleText().contains(
        QStringLiteral("Error: cannot write volumes/reference.swvol")));

    auto* combo = panel.findChild<QComboBox*>(QStringLiteral("logLevel"));
    QVERIFY(combo != nullptr);
    combo->setCurrentIndex(combo->findData(static_cast<int>(LogLevel::Debug)));
    QCOMPARE(panel.minimumLevel(), LogLevel::Debug);
    QCOMPARE(panel.visibleLineCount(), 4);
    QVERIFY(panel.visibleText().contains(QStringLiteral("Debug: voxel block 17 allocated")));
    panel.setMinimumLevel(LogLevel::Warning);
    QCOMPARE(combo->currentData().toInt(), static_cast<int>(LogLevel::Warning));
    QCOMPARE(panel.visibleLineCount(), 2);
    panel.setMinimumLevel(LogLevel::Error);
    QCOMPARE(panel.visibleLineCount(), 1);
    QCOMPARE(panel.lineCount(), 4);  // hidden, not dropped

    // Time stamps lead each line.
    const QString line = panel.visibleText();
    QVERIFY2(
        QRegularExpression(QStringLiteral("^\\d\\d:\\d\\d:\\d\\d  Error: ")).match(line).hasMatch(),
        qPrintable(line));
  }

  void theLineCapHolds() {
    LogPanel panel;
    panel.setMaxLines(100);
    for (int i = 0; i < 250; ++i) {
      sw::log(i % 2 ? LogLevel::Debug : LogLevel::Info, "line " + std::to_string(i));
    }
    QTRY_VERIFY(panel.entries().size() == 100 &&
                panel.entries().back().text == QStringLiteral("line 249"));
    QCOMPARE(panel.entries().front().text, QStringLiteral("line 150"));
    // Only the kept Info lines are shown: 150, 152, ..., 248.
    QCOMPARE(panel.visibleLineCount(), 50);
    QVERIFY(panel.visibleText().contains(QStringLiteral("line 150")));
    QVERIFY(!panel.visibleText().contains(QStringLiteral("line 148")));
    panel.setMinimumLevel(LogLevel::Debug);
    QCOMPARE(panel.visibleLineCount(), 100);
    for (int i = 0; i < 30; ++i)
      panel.append(LogLevel::Warning, QStringLiteral("more %1").arg(i));
    QCOMPARE(panel.lineCount(), 100);
    QCOMPARE(panel.visibleLineCount(), 100);
    QVERIFY(!panel.visibleText().contains(QStringLiteral("line 179\n")));
    QVERIFY(panel.visibleText().contains(QStringLiteral("line 180")));
  }

  void multiLineMessagesStayOneEntry() {
    LogPanel panel;
    panel.append(LogLevel::Error, QStringLiteral("first\nsecond"));
    QCOMPARE(panel.visibleLineCount(), 1);
    QVERIFY(panel.visibleText().endsWith(QStringLiteral("first\nsecond")));
  }

  void clearEmptiesThePanel() {
    LogPanel panel;
    panel.append(LogLevel::Info, QStringLiteral("something"));
    panel.clear();
    QCOMPARE(panel.lineCount(), 0);
    QCOMPARE(panel.visibleLineCount(), 0);
  }

  void jobMessagesArrive() {
    LogPanel panel;
    sw::ui::JobRunner runner;
    runner.start(QStringLiteral("Fusing the reference"), [](sw::Progress&) {});
    runner.start(QStringLiteral("Reading the volume"), [](sw::Progress&) {
      throw sw::InputError("volumes/current.swvol", "truncated after 12 blocks");
    });
    QVERIFY(runner.waitForIdle(5000));
    QTRY_COMPARE(panel.lineCount(), 4);
    const QString text = panel.visibleText();
    QVERIFY2(text.contains(QStringLiteral("Fusing the reference: started")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("Fusing the reference: finished in ")), qPrintable(text));
    QVERIFY2(
        text.contains(QStringLiteral("Error: Reading the volume: failed: volumes/current.swvol: "
                                     "truncated after 12 blocks")),
        qPrintable(text));
    QCOMPARE(panel.entries().back().level, LogLevel::Error);
  }

  void theSinkIsRestoredAfterDestruction() {
    Collector before;
    sw::ui::ScopedLogSink outer(before.sink());
    sw::logInfo("to the collector");
    QCOMPARE(before.size(), std::size_t{1});
    {
      LogPanel panel;
      sw::logInfo("to the panel");
      QTRY_COMPARE(panel.lineCount(), 1);
      QCOMPARE(before.size(), std::size_t{1});  // the panel had it, not the collector
      // Messages still in flight when the panel goes must not reach a dead panel.
      std::thread t([] {
        for (int i = 0; i < 2000; ++i)
          sw::logInfo("late " + std::to_string(i));
      });
      QTest::qWait(1);
      t.join();
    }
    QTest::qWait(20);  // a queued drain for the dead panel is dropped
    sw::logInfo("back to the collector");
    QCOMPARE(before.size(), std::size_t{2});
    QCOMPARE(before.lines.back(), std::string("back to the collector"));
  }

  void panelsDestroyedOutOfOrderLeaveTheNewestSink() {
    Collector base;
    sw::ui::ScopedLogSink outer(base.sink());
    auto first = std::make_unique<LogPanel>();
    auto second = std::make_unique<LogPanel>();
    first.reset();  // not the newest: the second keeps logging
    sw::logInfo("second");
    QTRY_COMPARE(second->lineCount(), 1);
    second.reset();
    sw::logInfo("base");
    QCOMPARE(base.size(), std::size_t{1});
    QCOMPARE(sw::ui::ScopedLogSink::depth(), 1);
  }

  void looksRight() {
    LogPanel panel;
    panel.resize(760, 260);
    panel.setMinimumLevel(LogLevel::Debug);
    panel.append(LogLevel::Info,
                 QStringLiteral("Opened reference campaign /data/shaft2/2026-04 (412 frames)"));
    panel.append(LogLevel::Info, QStringLiteral("Fusing the reference: started"));
    panel.append(LogLevel::Debug, QStringLiteral("fusion: 18 034 blocks allocated, 71.4 MiB"));
    panel.append(LogLevel::Info, QStringLiteral("Fusing the reference: finished in 12.4 s"));
    panel.append(LogLevel::Warning,
                 QStringLiteral("frame 233 has no points inside the shaft (frames/000233.ply)"));
    panel.append(LogLevel::Info, QStringLiteral("Aligning the current campaign: started"));
    panel.append(
        LogLevel::Error,
        QStringLiteral(
            "Reading the volume: failed: volumes/current.swvol: truncated after 12 blocks"));
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    screenshot(panel, "log-panel.png");
  }
};

QTEST_MAIN(TestLogPanel)
#include "test_log_panel.moc"
