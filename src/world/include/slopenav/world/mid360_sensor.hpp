#pragma once
// The Livox Mid-360 model: every firing of the shared scan pattern is cast into the scene from
// the sensor's true pose at its own firing time (so motion distortion is real), and returns a
// point in the sensor frame at that instant, or an invalid return at the origin.
//
// Invalid returns, as the real driver reports them (a point exactly at (0, 0, 0)):
//  - no echo: sky, or an object beyond the maximum range for its reflectivity;
//  - the near-range blind effect: an object closer than ~1 m turns a share of its returns
//    invalid, following the curve the paper measured (Sec. "Infinite Points Ray Casting").
// Randomness (range noise, blind decisions, pass-through of nets and foliage) is a pure function
// of (seed, firing index), so a frame is the same whatever order frames are captured in.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include "slopenav/common/config.hpp"
#include "slopenav/common/pose.hpp"
#include "slopenav/msgs/lidar.hpp"
#include "slopenav/msgs/mid360_pattern.hpp"
#include "slopenav/world/scene.hpp"

namespace slopenav::world {

struct Mid360SensorConfig {
  msgs::Mid360PatternConfig pattern;
  int lidar_id = 0;
  double frame_rate_hz = 30.0;        ///< the paper's frame rate (driver default is 10 Hz)
  double range_noise_sigma_m = 0.02;  ///< Mid-360 range precision (1 sigma)
  double min_range_m = 0.1;           ///< spec blind zone: nothing closer ever returns
  /// Maximum range by reflectivity: R(rho) = R10 * (rho / 0.1)^k, the power law through the
  /// two data-sheet points (40 m at 10 %, 70 m at 80 %), k = ln(R80 / R10) / ln 8 = 0.27.
  double max_range_at_10pct_m = 40.0;
  double max_range_at_80pct_m = 70.0;
  /// Near-range blind effect: share of invalid returns vs distance, piecewise linear, held
  /// constant beyond the table's ends. From the paper: ~80 % very close, ~10 % at 1 m, ~0 beyond.
  std::vector<double> blind_distance_m{0.1, 1.0, 1.2};
  std::vector<double> blind_invalid_ratio{0.8, 0.1, 0.0};
  /// Pose of the LiDAR frame in the body frame (FLU).
  Pose body_from_lidar{Vec3(0.0, 0.0, 0.10), Quat::Identity()};
  /// Position of the built-in IMU (ICM-40609) in the LiDAR frame, as on the real unit.
  Vec3 imu_offset_m{0.011, 0.02329, -0.04412};

  /// Reads the whole of lidar.yaml: `pattern`, `sensor`, `extrinsic`.
  static Mid360SensorConfig fromYaml(const ConfigNode& root);
  /// Loads a lidar.yaml and rejects unknown keys.
  static Mid360SensorConfig loadFile(const std::filesystem::path& file);

  double maxRangeFor(double reflectivity) const;
  double blindInvalidRatio(double distance) const;
};

/// Counters of one capture (what happened to each firing).
struct CaptureStats {
  std::size_t firings = 0;
  std::size_t valid = 0;
  std::size_t no_echo = 0;   ///< nothing hit within the cast range
  std::size_t too_weak = 0;  ///< hit beyond the range for its reflectivity
  std::size_t blind = 0;     ///< lost to min range or the near-range blind effect
};

class Mid360Sensor {
 public:
  /// `scene` must outlive the sensor. `seed` keys all of the sensor's randomness.
  Mid360Sensor(const Mid360SensorConfig& config, const Scene& scene, std::uint64_t seed);

  /// Every firing in [t_begin, t_end) (t_begin >= 0, at most 4 s long), cast from
  /// sensor_pose_at(firing time) (the LiDAR's world pose), actors frozen at t_scene.
  msgs::LidarFrame capture(TimeNs t_begin, TimeNs t_end, const std::function<Pose(TimeNs)>& sensor_pose_at,
                           TimeNs t_scene, CaptureStats* stats = nullptr) const;
  /// The same, cast from the body's sampled trajectory (sorted by stamp; the pose at a firing is
  /// poseAt(body_trajectory, t).compose(bodyFromLidar()), to 1e-15 rad): the samples are walked
  /// in firing order and the slerp between two samples is set up once, not per beam.
  msgs::LidarFrame capture(TimeNs t_begin, TimeNs t_end, const std::vector<StampedPose>& body_trajectory,
                           TimeNs t_scene, CaptureStats* stats = nullptr) const;

  const Mid360SensorConfig& config() const { return config_; }
  const msgs::Mid360Pattern& pattern() const { return pattern_; }
  TimeNs framePeriod() const { return periodOf(config_.frame_rate_hz); }
  const Pose& bodyFromLidar() const { return config_.body_from_lidar; }
  /// IMU position in the LiDAR frame (m), for the IMU model.
  const Vec3& imuOffset() const { return config_.imu_offset_m; }
  /// Length of every cast ray: the maximum range at the scene's highest reflectivity.
  double castRange() const { return cast_range_; }

 private:
  template <class SensorPoseAt>
  msgs::LidarFrame captureWith(TimeNs t_begin, TimeNs t_end, SensorPoseAt& sensor_pose_at, TimeNs t_scene,
                               CaptureStats* stats) const;

  Mid360SensorConfig config_;
  msgs::Mid360Pattern pattern_;
  const Scene& scene_;
  std::uint64_t seed_;
  double cast_range_;
  std::vector<double> max_range_by_object_;  ///< maxRangeFor(reflectivity) of each scene object
};

}  // namespace slopenav::world
