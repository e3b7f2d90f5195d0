#include "ui/jobs/EventLoopMonitor.h"

#include <algorithm>

namespace sw::ui {

EventLoopMonitor::EventLoopMonitor(int interval_ms, QObject* parent)
    : QObject(parent), m_interval_ms(std::max(1, interval_ms)) {
  // A precise timer: a coarse one may fire up to 5 % late by design, which is not a stall.
  m_timer.setTimerType(Qt::PreciseTimer);
  m_timer.setInterval(m_interval_ms);
  connect(&m_timer, &QTimer::timeout, this, [this] {
    const qint64 now = m_clock.nsecsElapsed();
    record(static_cast<double>(now - m_last_tick_ns) * 1e-6);
    m_last_tick_ns = now;
  });
}

void EventLoopMonitor::start() {
  m_ticks = 0;
  m_total_gap_ms = 0;
  m_max_gap_ms = 0;
  m_max_stall_ms = 0;
  m_max_stall_end_ms = 0;
  m_histogram.fill(0);
  m_stalls_ms.clear();
  m_clock.start();
  m_last_tick_ns = 0;
  m_timer.start();
}

void EventLoopMonitor::stop() {
  if (!m_timer.isActive()) return;
  m_timer.stop();
  const double since_last_ms = static_cast<double>(m_clock.nsecsElapsed() - m_last_tick_ns) * 1e-6;
  // Shorter than an interval: the next tick was simply not due yet.
  if (since_last_ms > m_interval_ms) record(since_last_ms);
}

void EventLoopMonitor::record(double gap_ms) {
  ++m_ticks;
  m_total_gap_ms += gap_ms;
  m_max_gap_ms = std::max(m_max_gap_ms, gap_ms);
  const double stall_ms = std::max(0.0, gap_ms - m_interval_ms);
  if (stall_ms > m_max_stall_ms) {
    m_max_stall_ms = stall_ms;
    m_max_stall_end_ms = elapsedMs();
  }
  const auto bucket = static_cast<std::size_t>(
      std::upper_bound(kBucketLimitsMs.begin(), kBucketLimitsMs.end(), stall_ms) -
      kBucketLimitsMs.begin());
  ++m_histogram[bucket];
  if (stall_ms > 1.0) m_stalls_ms.push_back(static_cast<float>(stall_ms));
}

double EventLoopMonitor::meanGapMs() const {
  return m_ticks == 0 ? 0.0 : m_total_gap_ms / m_ticks;
}

int EventLoopMonitor::stallsLongerThan(double ms) const {
  return static_cast<int>(std::count_if(m_stalls_ms.begin(), m_stalls_ms.end(),
                                        [ms](float s) { return static_cast<double>(s) > ms; }));
}

QString EventLoopMonitor::summary() const {
  return QStringLiteral(
             "%1 ticks of %2 ms, mean gap %3 ms, max stall %4 ms (ending at %7 ms), stalls > 25 "
             "ms: %5, > 100 ms: %6")
      .arg(m_ticks)
      .arg(m_interval_ms)
      .arg(meanGapMs(), 0, 'f', 1)
      .arg(m_max_stall_ms, 0, 'f', 1)
      .arg(stallsLongerThan(25))
      .arg(stallsLongerThan(100))
      .arg(m_max_stall_end_ms, 0, 'f', 0);
}

}  // namespace sw::ui
