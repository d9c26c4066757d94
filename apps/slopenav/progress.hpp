#pragma once
// A progress line on stderr, rewritten in place while a long command runs.

#include <cstdio>
#include <string>

#include "slopenav/common/stopwatch.hpp"

namespace slopenav::app {

class Progress {
 public:
  explicit Progress(double total_s) : total_s_(total_s) {}

  /// Redraws at most a few times per second.
  void update(double done_s, const std::string& detail) {
    if (last_draw_.elapsedMs() < 250.0) return;
    last_draw_.restart();
    const double wall_s = wall_.elapsedMs() * 1e-3;
    std::fprintf(stderr, "\r  %6.1f / %.0f s simulated (%3.0f %%), %.1fx real time, %s   ", done_s, total_s_,
                 100.0 * done_s / total_s_, wall_s > 0 ? done_s / wall_s : 0.0, detail.c_str());
    std::fflush(stderr);
  }
  void finish() const { std::fprintf(stderr, "\n"); }

 private:
  double total_s_;
  Stopwatch wall_;
  Stopwatch last_draw_;
};

}  // namespace slopenav::app
