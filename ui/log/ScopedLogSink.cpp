#include "ui/log/ScopedLogSink.h"

#include <algorithm>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace sw::ui {
namespace {

std::mutex& stackMutex() {
  static std::mutex m;
  return m;
}

std::vector<const ScopedLogSink*>& stack() {
  static std::vector<const ScopedLogSink*> s;
  return s;
}

// The sink that was installed before the first ScopedLogSink (core's default, or the
// application's), put back when the last one goes.
LogSink& baseSink() {
  static LogSink base;
  return base;
}

}  // namespace

// Installed sinks are copies: the object may die while core still holds its sink.
ScopedLogSink::ScopedLogSink(LogSink sink) : m_sink(std::move(sink)) {
  const std::lock_guard lock(stackMutex());
  stack().push_back(this);
  LogSink previous = setLogSink(m_sink);
  if (stack().size() == 1) baseSink() = std::move(previous);
}

ScopedLogSink::~ScopedLogSink() {
  const std::lock_guard lock(stackMutex());
  auto& s = stack();
  const bool was_top = !s.empty() && s.back() == this;
  s.erase(std::remove(s.begin(), s.end(), this), s.end());
  // Destroyed out of order: the newer sink stays, and this one is simply forgotten.
  if (!was_top) return;
  // After setLogSink returns, no thread is inside the old sink any more (core calls the sink
  // under the same mutex), so whatever it captured may go.
  if (s.empty())
    setLogSink(std::exchange(baseSink(), LogSink()));
  else
    setLogSink(s.back()->m_sink);
}

int ScopedLogSink::depth() {
  const std::lock_guard lock(stackMutex());
  return static_cast<int>(stack().size());
}

}  // namespace sw::ui
