#include "slopenav/vehicle/wind_model.hpp"

#include <cmath>
#include <stdexcept>

namespace slopenav::vehicle {

WindParams WindParams::fromYaml(const ConfigNode& node) {
  WindParams p;
  node.read("mean_velocity_mps", p.mean_velocity_mps, Range::closed(-30.0, 30.0));
  node.read("gust_std_mps", p.gust_std_mps, Range::closed(0.0, 15.0));
  node.read("gust_correlation_time_s", p.gust_correlation_time_s, Range{0.0, 600.0, true, false});
  node.read("grid_step_s", p.grid_step_s, Range::closed(0.0005, 0.1));
  return p;
}

WindModel::WindModel(const WindParams& params, std::uint64_t seed)
    : params_(params), grid_step_(fromSeconds(params.grid_step_s)), rng_(Rng(seed).fork(0x57494E44)) {
  if (grid_step_ <= 0 || !(params.gust_correlation_time_s.minCoeff() > 0.0)) {
    throw std::invalid_argument("WindModel: grid step and correlation times must be positive");
  }
  for (int axis = 0; axis < 3; ++axis) {
    decay_[axis] = std::exp(-toSeconds(grid_step_) / params.gust_correlation_time_s[axis]);
    innovation_[axis] = params.gust_std_mps[axis] * std::sqrt(1.0 - decay_[axis] * decay_[axis]);
  }
  // Start from the stationary distribution, so statistics hold from t = 0.
  const double x = rng_.normal(), y = rng_.normal(), z = rng_.normal();
  gust_[0] = params.gust_std_mps.cwiseProduct(Vec3(x, y, z));
  gust_[1] = nextGust(gust_[0]);
}

Vec3 WindModel::nextGust(const Vec3& gust) {
  const double x = rng_.normal(), y = rng_.normal(), z = rng_.normal();
  return decay_.cwiseProduct(gust) + innovation_.cwiseProduct(Vec3(x, y, z));
}

void WindModel::advanceGrid() {
  gust_[0] = gust_[1];
  gust_[1] = nextGust(gust_[0]);
  ++grid_index_;
}

Vec3 WindModel::velocityAt(TimeNs t) {
  if (t < grid_index_ * grid_step_) {
    throw std::invalid_argument("WindModel::velocityAt: time went back before the current gust interval");
  }
  while (t >= (grid_index_ + 1) * grid_step_) advanceGrid();
  const double s = static_cast<double>(t - grid_index_ * grid_step_) / static_cast<double>(grid_step_);
  return params_.mean_velocity_mps + (1.0 - s) * gust_[0] + s * gust_[1];
}

}  // namespace slopenav::vehicle
