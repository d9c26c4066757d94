#pragma once
// Wind (config/wind.yaml): a mean vector plus gusts.
//
// Each axis of the gust is a first-order Gauss-Markov process (Ornstein-Uhlenbeck: white noise
// through a first-order low-pass, the spectral shape of the Dryden model's longitudinal
// component) with a standard deviation (gust intensity) and a correlation time. It is
// generated exactly on a fixed time grid starting at t = 0, from the stationary distribution,
// and linearly interpolated between grid points, so velocityAt(t) is a function of (seed, t)
// alone, whatever the sequence of calls, as long as times do not go back.

#include <cstdint>

#include "slopenav/common/config.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::vehicle {

struct WindParams {
  /// Mean wind velocity, world ENU, m/s (the direction the air moves to).
  Vec3 mean_velocity_mps = Vec3::Zero();
  /// Gust standard deviation per world axis, m/s.
  Vec3 gust_std_mps = Vec3::Zero();
  /// Gust correlation time per world axis, s.
  Vec3 gust_correlation_time_s{2.0, 2.0, 1.0};
  /// Grid step of the gust process, s.
  double grid_step_s = 0.01;

  static WindParams fromYaml(const ConfigNode& node);
};

class WindModel {
 public:
  WindModel(const WindParams& params, std::uint64_t seed);

  const WindParams& params() const { return params_; }

  /// Wind velocity at time t (world, m/s). t must be >= 0 and not earlier than the grid
  /// interval of the previous call (std::invalid_argument otherwise).
  Vec3 velocityAt(TimeNs t);

 private:
  Vec3 nextGust(const Vec3& gust);
  void advanceGrid();

  WindParams params_;
  TimeNs grid_step_;
  Vec3 decay_;       // exp(-step / tau) per axis
  Vec3 innovation_;  // std of the per-step innovation per axis
  Rng rng_;
  std::int64_t grid_index_ = 0;  // gust_[0] is at grid_index_, gust_[1] at grid_index_ + 1
  Vec3 gust_[2];
};

}  // namespace slopenav::vehicle
