#include "slopenav/vehicle/imu_model.hpp"

#include <cmath>
#include <stdexcept>

namespace slopenav::vehicle {

ImuParams ImuParams::fromYaml(const ConfigNode& node) {
  ImuParams p;
  node.read("rate_hz", p.rate_hz, Range::closed(1.0, 10000.0));
  node.read("gyro_noise_density", p.gyro_noise_density, Range::closed(0.0, 1.0));
  node.read("accel_noise_density", p.accel_noise_density, Range::closed(0.0, 10.0));
  node.read("gyro_bias_random_walk", p.gyro_bias_random_walk, Range::closed(0.0, 1.0));
  node.read("accel_bias_random_walk", p.accel_bias_random_walk, Range::closed(0.0, 10.0));
  node.read("gyro_bias_initial_sigma", p.gyro_bias_initial_sigma, Range::closed(0.0, 1.0));
  node.read("accel_bias_initial_sigma", p.accel_bias_initial_sigma, Range::closed(0.0, 5.0));
  node.read("vibration_gyro_sigma", p.vibration_gyro_sigma, Range::closed(0.0, 5.0));
  node.read("vibration_accel_sigma", p.vibration_accel_sigma, Range::closed(0.0, 50.0));
  node.read("output_in_g", p.output_in_g);
  return p;
}

double ImuParams::gyroNoiseSigma() const { return gyro_noise_density * std::sqrt(rate_hz); }
double ImuParams::accelNoiseSigma() const { return accel_noise_density * std::sqrt(rate_hz); }

Vec3 specificForceAt(const RigidBodyMotion& motion, const Vec3& lever_arm) {
  const Vec3& w = motion.body_rate;
  const Vec3 gravity_world(0.0, 0.0, -kGravity);
  return motion.orientation.conjugate() * (motion.linear_acceleration - gravity_world) +
         motion.angular_acceleration.cross(lever_arm) + w.cross(w.cross(lever_arm));
}

namespace {
// Sub-streams of the seed, one per noise source, so that enabling one never shifts another.
enum Stream : std::uint64_t { kInitialBias = 1, kGyroNoise, kAccelNoise, kBiasWalk, kVibration };
}  // namespace

ImuModel::ImuModel(const ImuParams& params, std::uint64_t seed)
    : params_(params),
      period_(periodOf(params.rate_hz)),
      gyro_noise_rng_(Rng(seed).fork(kGyroNoise)),
      accel_noise_rng_(Rng(seed).fork(kAccelNoise)),
      bias_walk_rng_(Rng(seed).fork(kBiasWalk)),
      vibration_rng_(Rng(seed).fork(kVibration)) {
  Rng initial = Rng(seed).fork(kInitialBias);
  gyro_bias_ = gaussian(initial, params_.gyro_bias_initial_sigma);
  accel_bias_ = gaussian(initial, params_.accel_bias_initial_sigma);
}

Vec3 ImuModel::gaussian(Rng& rng, double sigma) {
  const double x = rng.normal(), y = rng.normal(), z = rng.normal();
  return sigma * Vec3(x, y, z);
}

msgs::ImuSample ImuModel::sample(TimeNs t, const RigidBodyMotion& motion) {
  if (has_sampled_ && t <= last_sample_time_) {
    throw std::invalid_argument("ImuModel::sample: sample times must increase");
  }
  if (!motion.orientation.coeffs().allFinite() || !motion.body_rate.allFinite() ||
      !motion.angular_acceleration.allFinite() || !motion.linear_acceleration.allFinite() ||
      !std::isfinite(motion.rotor_load)) {
    throw std::invalid_argument("ImuModel::sample: non-finite motion");
  }
  if (has_sampled_) {
    const double sqrt_dt = std::sqrt(toSeconds(t - last_sample_time_));
    gyro_bias_ += gaussian(bias_walk_rng_, params_.gyro_bias_random_walk * sqrt_dt);
    accel_bias_ += gaussian(bias_walk_rng_, params_.accel_bias_random_walk * sqrt_dt);
  }
  has_sampled_ = true;
  last_sample_time_ = t;
  next_sample_time_ = (t / period_ + 1) * period_;

  const Quat body_to_imu = params_.imu_in_body.orientation.conjugate();
  const double load = std::max(0.0, motion.rotor_load);
  const Vec3 gyro_noise = gaussian(gyro_noise_rng_, params_.gyroNoiseSigma()) +
                          gaussian(vibration_rng_, params_.vibration_gyro_sigma * load);
  const Vec3 accel_noise = gaussian(accel_noise_rng_, params_.accelNoiseSigma()) +
                           gaussian(vibration_rng_, params_.vibration_accel_sigma * load);

  msgs::ImuSample s;
  s.stamp = t;
  s.angular_velocity = body_to_imu * motion.body_rate + gyro_bias_ + gyro_noise;
  s.linear_acceleration =
      body_to_imu * specificForceAt(motion, params_.imu_in_body.position) + accel_bias_ + accel_noise;
  if (params_.output_in_g) s.linear_acceleration /= kGravity;
  return s;
}

}  // namespace slopenav::vehicle
