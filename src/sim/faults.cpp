#include "slopenav/sim/faults.hpp"

#include <cmath>
#include <limits>

namespace slopenav::sim {

namespace {

constexpr double kHugeCoordinate = 1e9;  // m: far beyond any sensor's range, still finite

Vec3 randomDirection(Rng& rng) {
  Vec3 d(rng.normal(), rng.normal(), rng.normal());
  const double n = d.norm();
  return n > 1e-9 ? Vec3(d / n) : Vec3::UnitX();
}

}  // namespace

const char* toString(FaultType type) {
  switch (type) {
    case FaultType::LidarDropout:
      return "lidar_dropout";
    case FaultType::LidarFrameDrop:
      return "lidar_frame_drop";
    case FaultType::ImuGap:
      return "imu_gap";
    case FaultType::ImuSpike:
      return "imu_spike";
    case FaultType::ImuSaturation:
      return "imu_saturation";
    case FaultType::TimestampJump:
      return "timestamp_jump";
    case FaultType::CorruptPoints:
      return "corrupt_points";
    case FaultType::JoystickLoss:
      return "joystick_loss";
    case FaultType::StuckSticks:
      return "stuck_sticks";
    case FaultType::InvalidSticks:
      return "invalid_sticks";
  }
  return "unknown";
}

bool Fault::activeAt(TimeNs t) const {
  const double s = toSeconds(t);
  return s >= start_s && s < start_s + duration_s;
}

Fault Fault::fromYaml(const ConfigNode& node) {
  Fault f;
  node.require("type");
  node.require("start_s");
  node.require("duration_s");
  std::string type;
  node.read("type", type,
            {"lidar_dropout", "lidar_frame_drop", "imu_gap", "imu_spike", "imu_saturation", "timestamp_jump",
             "corrupt_points", "joystick_loss", "stuck_sticks", "invalid_sticks"});
  for (FaultType t :
       {FaultType::LidarDropout, FaultType::LidarFrameDrop, FaultType::ImuGap, FaultType::ImuSpike,
        FaultType::ImuSaturation, FaultType::TimestampJump, FaultType::CorruptPoints, FaultType::JoystickLoss,
        FaultType::StuckSticks, FaultType::InvalidSticks}) {
    if (type == toString(t)) f.type = t;
  }
  node.read("start_s", f.start_s, Range::closed(0.0, 3600.0));
  node.read("duration_s", f.duration_s, Range{0.0, 3600.0, true, false});
  switch (f.type) {
    case FaultType::LidarFrameDrop:
      node.require("probability");
      node.read("probability", f.probability, Range{0.0, 1.0, true, false});
      break;
    case FaultType::ImuSpike:
      node.require("probability");
      node.read("probability", f.probability, Range{0.0, 1.0, true, false});
      node.read("accel_mps2", f.accel_mps2, Range::closed(0.0, 1000.0));
      node.read("gyro_rad_s", f.gyro_rad_s, Range::closed(0.0, 100.0));
      if (f.accel_mps2 == 0.0 && f.gyro_rad_s == 0.0) {
        node.fail("accel_mps2", "an imu_spike needs accel_mps2 or gyro_rad_s above 0");
      }
      break;
    case FaultType::ImuSaturation:
      f.accel_mps2 = std::numeric_limits<double>::infinity();
      f.gyro_rad_s = std::numeric_limits<double>::infinity();
      node.read("accel_limit_mps2", f.accel_mps2, Range{0.0, 1000.0, true, false});
      node.read("gyro_limit_rad_s", f.gyro_rad_s, Range{0.0, 100.0, true, false});
      if (std::isinf(f.accel_mps2) && std::isinf(f.gyro_rad_s)) {
        node.fail("accel_limit_mps2", "an imu_saturation needs accel_limit_mps2 or gyro_limit_rad_s");
      }
      break;
    case FaultType::TimestampJump: {
      node.require("sensor");
      node.require("jump_s");
      std::string sensor;
      node.read("sensor", sensor, {"imu", "lidar", "joystick"});
      f.sensor = sensor == "imu"     ? FaultSensor::Imu
                 : sensor == "lidar" ? FaultSensor::Lidar
                                     : FaultSensor::Joystick;
      node.read("jump_s", f.jump_s, Range::closed(-60.0, 60.0));
      if (f.jump_s == 0.0) node.fail("jump_s", "a timestamp_jump needs a jump other than 0 s");
      break;
    }
    case FaultType::CorruptPoints: {
      node.require("kind");
      std::string kind;
      node.read("kind", kind, {"nan", "huge", "origin"});
      f.corruption = kind == "nan"    ? PointCorruption::NotANumber
                     : kind == "huge" ? PointCorruption::Huge
                                      : PointCorruption::Origin;
      node.read("fraction", f.fraction, Range{0.0, 1.0, true, false});
      break;
    }
    case FaultType::LidarDropout:
    case FaultType::ImuGap:
    case FaultType::JoystickLoss:
    case FaultType::StuckSticks:
    case FaultType::InvalidSticks:
      break;
  }
  return f;
}

FaultInjector::FaultInjector(std::vector<Fault> faults, std::uint64_t seed)
    : faults_(std::move(faults)), hits_(faults_.size(), 0), rng_(seed), frozen_(faults_.size()) {}

bool FaultInjector::applyToImu(msgs::ImuSample& sample, TimeNs now) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (!f.activeAt(now)) continue;
    switch (f.type) {
      case FaultType::ImuGap:
        ++hits_[i];
        return false;
      case FaultType::ImuSpike:
        if (rng_.uniform() < f.probability) {
          sample.linear_acceleration += f.accel_mps2 * randomDirection(rng_);
          sample.angular_velocity += f.gyro_rad_s * randomDirection(rng_);
          ++hits_[i];
        }
        break;
      case FaultType::ImuSaturation: {
        const Vec3 a = sample.linear_acceleration.cwiseMax(-f.accel_mps2).cwiseMin(f.accel_mps2);
        const Vec3 w = sample.angular_velocity.cwiseMax(-f.gyro_rad_s).cwiseMin(f.gyro_rad_s);
        if (a != sample.linear_acceleration || w != sample.angular_velocity) ++hits_[i];
        sample.linear_acceleration = a;
        sample.angular_velocity = w;
        break;
      }
      case FaultType::TimestampJump:
        if (f.sensor == FaultSensor::Imu) {
          sample.stamp += fromSeconds(f.jump_s);
          ++hits_[i];
        }
        break;
      default:
        break;
    }
  }
  return true;
}

bool FaultInjector::applyToLidar(msgs::LidarFrame& frame, TimeNs now) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (!f.activeAt(now)) continue;
    switch (f.type) {
      case FaultType::LidarDropout:
        ++hits_[i];
        return false;
      case FaultType::LidarFrameDrop:
        if (rng_.uniform() < f.probability) {
          ++hits_[i];
          return false;
        }
        break;
      case FaultType::TimestampJump:
        if (f.sensor == FaultSensor::Lidar) {
          frame.timebase_ns += fromSeconds(f.jump_s);
          ++hits_[i];
        }
        break;
      case FaultType::CorruptPoints: {
        const float value = f.corruption == PointCorruption::NotANumber
                                ? std::numeric_limits<float>::quiet_NaN()
                            : f.corruption == PointCorruption::Huge ? static_cast<float>(kHugeCoordinate)
                                                                    : 0.0f;
        for (msgs::LidarPoint& p : frame.points) {
          if (f.fraction < 1.0 && rng_.uniform() >= f.fraction) continue;
          p.x = p.y = p.z = value;
        }
        ++hits_[i];
        break;
      }
      default:
        break;
    }
  }
  return true;
}

bool FaultInjector::applyToJoystick(msgs::JoystickCommand& command, TimeNs now) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (!f.activeAt(now)) {
      frozen_[i].reset();
      continue;
    }
    switch (f.type) {
      case FaultType::JoystickLoss:
        ++hits_[i];
        return false;
      case FaultType::StuckSticks: {
        if (!frozen_[i]) frozen_[i] = command;
        const TimeNs stamp = command.stamp;
        command = *frozen_[i];
        command.stamp = stamp;
        ++hits_[i];
        break;
      }
      case FaultType::InvalidSticks:
        command.forward = command.left = command.up = command.yaw = std::numeric_limits<double>::quiet_NaN();
        ++hits_[i];
        break;
      case FaultType::TimestampJump:
        if (f.sensor == FaultSensor::Joystick) {
          command.stamp += fromSeconds(f.jump_s);
          ++hits_[i];
        }
        break;
      default:
        break;
    }
  }
  return true;
}

}  // namespace slopenav::sim
