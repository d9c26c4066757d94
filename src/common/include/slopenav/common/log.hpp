#pragma once
// Where the core's modules report what they skipped or noticed: a sink injected by whoever builds
// them (the command-line program routes it to its log, the ROS node to rosout). The core itself
// depends on no logging library.

#include <fmt/format.h>

#include <functional>
#include <string>
#include <utility>

namespace slopenav {

enum class LogLevel { Info, Warn };

/// Receives one finished message (no trailing newline).
using LogSink = std::function<void(LogLevel, const std::string&)>;

/// Writes "[info] ..." or "[warning] ..." lines to stderr: the sink of a module built without one.
void logToStderr(LogLevel level, const std::string& message);

class Logger {
 public:
  explicit Logger(LogSink sink = logToStderr) : sink_(sink ? std::move(sink) : LogSink(logToStderr)) {}

  template <typename... Args>
  void info(fmt::format_string<Args...> format, Args&&... args) const {
    sink_(LogLevel::Info, fmt::format(format, std::forward<Args>(args)...));
  }
  template <typename... Args>
  void warn(fmt::format_string<Args...> format, Args&&... args) const {
    sink_(LogLevel::Warn, fmt::format(format, std::forward<Args>(args)...));
  }

 private:
  LogSink sink_;
};

}  // namespace slopenav
