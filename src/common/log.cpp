#include "slopenav/common/log.hpp"

#include <cstdio>

namespace slopenav {

void logToStderr(LogLevel level, const std::string& message) {
  // One call per line, so that lines of flights run side by side do not interleave.
  std::fprintf(stderr, "[%s] %s\n", level == LogLevel::Warn ? "warning" : "info", message.c_str());
}

}  // namespace slopenav
