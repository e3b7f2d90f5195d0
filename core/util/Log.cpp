#include "core/util/Log.h"

#include <iostream>
#include <mutex>

namespace sw {
namespace {

std::mutex& sinkMutex() {
  static std::mutex m;
  return m;
}

LogSink& sink() {
  static LogSink s = [](LogLevel level, std::string_view message) {
    if (level < LogLevel::Warning) return;
    std::cerr << (level == LogLevel::Error ? "error: " : "warning: ") << message << '\n';
  };
  return s;
}

}  // namespace

LogSink setLogSink(LogSink new_sink) {
  const std::lock_guard lock(sinkMutex());
  std::swap(sink(), new_sink);
  return new_sink;
}

void log(LogLevel level, std::string_view message) {
  const std::lock_guard lock(sinkMutex());
  if (sink()) sink()(level, message);
}

}  // namespace sw
