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

}  // namespace placegraph

#define PG_LOG(level)                                                        \
  if (::placegraph::LogLevel::level < ::placegraph::GetLogLevel()) {        \
  } else                                                                     \
    ::placegraph::LogMessage(::placegraph::LogLevel::level).stream()

#endif  // PLACEGRAPH_SERVICE_CORE_LOG_H_
