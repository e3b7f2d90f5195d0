#pragma once
// Measures how long the GUI event loop stalls: a timer asks to tick every `interval_ms`, and
// each tick records by how much the gap since the previous one exceeded the interval. A stall
// is time in which the GUI could not repaint or react to input. Issue 6 asks for no stall longer
// than 100 ms while a job runs; tests assert it with maxStallMs().

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <array>
#include <vector>

namespace sw::ui {

class EventLoopMonitor : public QObject {
  Q_OBJECT

 public:
  // Upper bounds of the histogram buckets, milliseconds; the last bucket is everything above.
  static constexpr std::array<double, 6> kBucketLimitsMs = {5, 10, 25, 50, 100, 250};
  static constexpr std::size_t kBuckets = kBucketLimitsMs.size() + 1;

  explicit EventLoopMonitor(int interval_ms = 10, QObject* parent = nullptr);

  // start() clears the statistics. stop() counts the time since the last tick as a gap too, so
  // a stall just before stop() is not missed.
  void start();
  void stop();
  bool isRunning() const { return m_timer.isActive(); }

  int intervalMs() const { return m_interval_ms; }
  int ticks() const { return m_ticks; }
  double maxStallMs() const { return m_max_stall_ms; }  // largest gap minus the interval
  double maxGapMs() const { return m_max_gap_ms; }
  // When the largest stall ended, milliseconds after start().
  double maxStallEndMs() const { return m_max_stall_end_ms; }
  // Milliseconds since start() (for relating stalls to events).
  double elapsedMs() const { return static_cast<double>(m_clock.nsecsElapsed()) * 1e-6; }
  double meanGapMs() const;
  // How many gaps had a stall in each bucket (see kBucketLimitsMs).
  const std::array<int, kBuckets>& histogram() const { return m_histogram; }
  int stallsLongerThan(double ms) const;
  // One line, e.g. "812 ticks, max stall 3.1 ms, stalls > 25 ms: 0".
  QString summary() const;

 private:
  void record(double gap_ms);

  int m_interval_ms;
  QTimer m_timer;
  QElapsedTimer m_clock;
  qint64 m_last_tick_ns = 0;
  int m_ticks = 0;
  double m_total_gap_ms = 0;
  double m_max_gap_ms = 0;
  double m_max_stall_ms = 0;
  double m_max_stall_end_ms = 0;
  std::array<int, kBuckets> m_histogram{};
  std::vector<float> m_stalls_ms;  // every stall above 1 ms, for stallsLongerThan()
};

}  // namespace sw::ui
