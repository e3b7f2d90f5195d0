#pragma once
// One small logger that the CLI and the GUI route (STYLE.md: no std::cout in algorithms).
// The sink is set once at start-up by the application; core only calls log().

#include <functional>
#include <string>
#include <string_view>

namespace sw {

enum class LogLevel { Debug, Info, Warning, Error };

using LogSink = std::function<void(LogLevel, std::string_view)>;

// Replaces the sink and returns the one it replaced (to put back later); thread-safe. Once it
// returns, no thread is inside the old sink any more. The default sink writes warnings and
// errors to stderr.
LogSink setLogSink(LogSink sink);
void log(LogLevel level, std::string_view message);

inline void logInfo(std::string_view m) {
  log(LogLevel::Info, m);
}
inline void logWarning(std::string_view m) {
  log(LogLevel::Warning, m);
}

}  // namespace sw
