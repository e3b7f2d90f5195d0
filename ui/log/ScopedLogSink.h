#pragma once
// Installs a log sink (core/util/Log.h) for the lifetime of an object and puts the one before it
// back afterwards. Nested scopes form a stack: a sink is restored when the one installed after
// it goes away, also when they are destroyed out of order; when the last scope ends, the sink
// that was installed before the first (core's default, or the application's) is back.

#include "core/util/Log.h"

namespace sw::ui {

class ScopedLogSink {
 public:
  explicit ScopedLogSink(LogSink sink);
  ~ScopedLogSink();
  ScopedLogSink(const ScopedLogSink&) = delete;
  ScopedLogSink& operator=(const ScopedLogSink&) = delete;

  // How many ScopedLogSinks are alive (for tests).
  static int depth();

 private:
  LogSink m_sink;
};

}  // namespace sw::ui
