#pragma once
// A self-contained synthetic world for the odometry's tests: an analytic scene ray-cast with the
// shared Mid-360 scan pattern, seen from a smooth analytic trajectory whose IMU readings are
// derived exactly (specific force including gravity, body rates), with optional noise.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "slopenav/common/pose.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/lio/lidar_inertial_odometry.hpp"
#include "slopenav/msgs/imu.hpp"
#include "slopenav/msgs/lidar.hpp"
#include "slopenav/msgs/mid360_pattern.hpp"

namespace slopenav::lio::synthetic {

/// Surfaces with closed-form ray intersections.
struct Scene {
  struct BoundedPlane {  ///< {x : normal . x = offset} inside `bounds`
    Vec3 normal;
    double offset;
    Eigen::AlignedBox3d bounds;
  };
  struct Cylinder {  ///< vertical, without caps
    Vec2 centre;
    double radius;
    double z_min, z_max;
  };
  std::vector<BoundedPlane> planes;
  std::vector<Eigen::AlignedBox3d> boxes;
  std::vector<Cylinder> cylinders;
  double max_range = 40.0;  ///< m; farther surfaces give no return

  /// Range along the unit direction to the first surface, if within max_range.
  std::optional<double> cast(const Vec3& origin, const Vec3& direction) const;
};

/// Ground, walls, boxes, trees, an overhanging canopy and a slope, over x in [-20, 60] m.
Scene makeCourtyard();
/// A single flat ground plane and nothing else (a degenerate view).
Scene makeFlatGround();

/// value(tau) = base + rate * tau + sum amplitude * sin(frequency * tau + phase).
struct Axis {
  struct Sine {
    double amplitude, frequency, phase;
  };
  double base = 0.0;
  double rate = 0.0;
  std::vector<Sine> sines;
};

struct MotionSample {
  Pose pose;                             ///< IMU to world
  Vec3 velocity = Vec3::Zero();          ///< world
  Vec3 acceleration = Vec3::Zero();      ///< world, gravity excluded
  Vec3 angular_velocity = Vec3::Zero();  ///< IMU frame
};

/// The IMU frame's trajectory: positions and Z-Y-X Euler angles (yaw, pitch, roll) as Axis
/// functions of a warped time tau(t) that stands still for `static_duration` and then eases
/// into motion over `ramp_duration` (continuous velocity and acceleration).
struct Trajectory {
  Axis x, y, z, yaw, pitch, roll;
  double static_duration = 1.0;
  double ramp_duration = 1.0;

  MotionSample at(TimeNs t) const;
};

/// A ~20 m flight at ~1.5 m/s with turns, weaving and tilts through the courtyard.
Trajectory makeCourtyardFlight();

/// The sensor rig as the odometry's configuration describes it.
struct Rig {
  Pose lidar_in_body;
  Pose imu_in_lidar;
  explicit Rig(const ExtrinsicsConfig& extrinsics = {})
      : lidar_in_body(extrinsics.lidar_in_body), imu_in_lidar(extrinsics.imu_in_lidar) {}
  Pose lidarInImu() const { return imu_in_lidar.inverse(); }
  Pose bodyInImu() const { return lidar_in_body.compose(imu_in_lidar).inverse(); }
};

struct ImuErrors {
  double gyro_std = 0.0;   ///< rad/s per sample
  double accel_std = 0.0;  ///< m/s^2 per sample
  Vec3 gyro_bias = Vec3::Zero();
  Vec3 accel_bias = Vec3::Zero();
  bool report_in_g = false;  ///< report the accelerometer in g, like the Mid-360
};

msgs::ImuSample imuSampleAt(const Trajectory& trajectory, TimeNs t, const ImuErrors& errors, Rng& rng);

/// Frame k of a LiDAR running at `frame_rate_hz`: the firings in [k, k + 1) / rate.
msgs::LidarFrame lidarFrame(const Scene& scene, const Trajectory& trajectory, const Rig& rig,
                            const msgs::Mid360Pattern& pattern, int k, double frame_rate_hz, double range_std,
                            Rng& rng);

/// World points of `frames` frames seen from a fixed LiDAR pose (a prior map).
std::vector<Vec3f> scanFromPose(const Scene& scene, const Pose& lidar, const msgs::Mid360Pattern& pattern,
                                int frames, double frame_rate_hz);

/// Hit point (world) of the beam of firing k, or nothing; used as the truth of a point.
std::optional<Vec3> worldHit(const Scene& scene, const Trajectory& trajectory, const Rig& rig,
                             const msgs::Mid360Pattern& pattern, std::uint64_t k);

/// Runs the odometry on the world, feeding IMU samples and frames in the order a driver would
/// deliver them (a frame when its last point is fired), and calling process() after each IMU
/// sample, like a nav loop.
struct FlightOptions {
  double duration_s = 10.0;
  double imu_rate_hz = 200.0;
  double frame_rate_hz = 30.0;
  double range_std = 0.0;
  ImuErrors imu;
  std::uint64_t seed = 1;
  std::vector<int> dropped_frames;                   ///< frame indices never delivered
  std::optional<std::pair<double, double>> imu_gap;  ///< [start, end) seconds without IMU
  int nan_points_per_frame = 0;                      ///< points of every frame replaced by NaN
  bool keep_registered_frames = false;
};

struct FlightResult {
  std::vector<msgs::Odometry> odometry;
  std::size_t imu_samples_fed = 0;
  std::vector<msgs::RegisteredFrame> registered;
};

FlightResult fly(LidarInertialOdometry& lio, const Scene& scene, const Trajectory& trajectory, const Rig& rig,
                 const FlightOptions& options);

/// Body pose truth at time t.
Pose trueBodyPose(const Trajectory& trajectory, const Rig& rig, TimeNs t);

/// Root-mean-square position error of `estimate` against the truth at the same stamps, after
/// the rigid (rotation + translation) alignment that minimises it.
double alignedAte(const std::vector<StampedPose>& estimate, const Trajectory& trajectory, const Rig& rig);

/// A configuration whose world frame is the truth's at the end of the static phase.
LioConfig configMatchingTruth(const Trajectory& trajectory, const Rig& rig, LioConfig config = {});

}  // namespace slopenav::lio::synthetic
