#pragma once
// Measures compute time. This is the only place that reads a wall clock, and it never feeds an
// algorithm's decisions: it exists for benchmarks, compute-time statistics and the optional
// latency injection of the closed-loop runner.

#include <chrono>

namespace slopenav {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  void restart() { start_ = std::chrono::steady_clock::now(); }
  double elapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace slopenav
