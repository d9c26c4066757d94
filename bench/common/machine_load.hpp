#pragma once
// How busy the machine was around a benchmark: absolute times on a shared machine are noisy,
// so every benchmark prints the load beside its figures.

#include <fstream>
#include <nlohmann/json.hpp>

namespace slopenav::bench {

/// The 1-minute load average (null where the system does not report it).
inline nlohmann::json loadAverage() {
  std::ifstream in("/proc/loadavg");
  double one_minute = 0.0;
  if (in >> one_minute) return one_minute;
  return nullptr;
}

}  // namespace slopenav::bench
