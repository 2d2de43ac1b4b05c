// Leveled logging to stderr for the daemon and tools: `PG_LOG(kInfo) << "stored " << n;`.
// One line per message with a timestamp and level; the level is set once at start-up.
#ifndef PLACEGRAPH_SERVICE_CORE_LOG_H_
#define PLACEGRAPH_SERVICE_CORE_LOG_H_

#include <optional>
#include <sstream>
#include <string_view>

namespace placegraph {

enum class LogLevel { kDebug = 0, kInfo, kWarning, kError };

void SetLogLevel(LogLevel level);
LogLevel GetLogLevel();
std::optional<LogLevel> ParseLogLevel(std::string_view name);  // debug|info|warning|error

// Collects one message and writes it to stderr, whole, when destroyed.
class LogMessage {
 public:
  explicit LogMessage(LogLevel level) : level_(level) {}
  ~LogMessage();
  LogMessage(const LogMessage&) = delete;
  LogMessage& operator=(const LogMessage&) = delete;
  std::ostringstream& stream() { return stream_; }

 private:
  LogLevel level_;
  std::ostringstream stream_;
};

// Turns the streamed message into void, so PG_LOG is one expression: safe after an `if` without
// braces (no dangling else), and nothing is formatted below the log level.
struct LogVoidify {
  void operator&(std::ostream&) {}
};

}  // namespace placegraph

#define PG_LOG(level)                                                    \
  (::placegraph::LogLevel::level < ::placegraph::GetLogLevel())          \
      ? (void)0                                                          \
      : ::placegraph::LogVoidify() & ::placegraph::LogMessage(::placegraph::LogLevel::level).stream()

#endif  // PLACEGRAPH_SERVICE_CORE_LOG_H_
