#pragma once
// LiDAR-inertial odometry in the style of FAST-LIO2, with IMU-rate output.
//
// Inputs: IMU samples (200 Hz) and Mid-360 frames (30 Hz) on one clock. Outputs:
//   - odometry of the vehicle body at every IMU sample, forward-propagated from the latest
//     filter state (addImu's return value, computed before any LiDAR work so its latency stays
//     in microseconds);
//   - one world-frame RegisteredFrame per processed LiDAR frame (takeRegisteredFrame()), with
//     the undistorted valid points, the invalid returns' firing time and line, and the LiDAR's
//     trajectory over the frame, for the mapping module.
//
// Single-threaded and deterministic. Call addImu() for each IMU sample and addLidar() for each
// frame, in any interleaving; frames are buffered and processed by process(), as soon as IMU
// data covers their last firing. A nav loop calls process() right after publishing the
// odometry of addImu(). The filter's results do not depend on when process() is called; only
// the odometry samples between a frame's end and its processing come from the older state.
//
// The world frame is ENU: z against gravity, origin and yaw set by initial_state (by default
// the body's position and heading at initialisation). The first frame builds the map unless a
// prior map was loaded, in which case the filter relocalises in it from the initial pose.

#include <deque>
#include <optional>
#include <vector>

#include "slopenav/common/log.hpp"
#include "slopenav/common/pose.hpp"
#include "slopenav/lio/imu_propagation.hpp"
#include "slopenav/lio/iterated_update.hpp"
#include "slopenav/lio/lio_config.hpp"
#include "slopenav/lio/lio_stats.hpp"
#include "slopenav/lio/local_map.hpp"
#include "slopenav/lio/navigation_state.hpp"
#include "slopenav/lio/scan_points.hpp"
#include "slopenav/lio/scan_undistortion.hpp"
#include "slopenav/lio/static_initializer.hpp"
#include "slopenav/lio/voxel_downsampler.hpp"
#include "slopenav/msgs/imu.hpp"
#include "slopenav/msgs/lidar.hpp"
#include "slopenav/msgs/odometry.hpp"
#include "slopenav/msgs/registered_frame.hpp"

namespace slopenav::lio {

class LidarInertialOdometry {
 public:
  /// `log` receives the skipped inputs and state changes worth a line (stderr by default).
  explicit LidarInertialOdometry(const LioConfig& config = {}, Logger log = Logger());

  /// Starts from a map of world points (e.g. a previous flight's) instead of building one from
  /// the first frame. Call before the first frame is processed.
  void loadPriorMap(const std::vector<Vec3f>& world_points);

  /// Takes one IMU sample. Returns the body odometry at the sample's stamp once initialised;
  /// nothing while initialising or for a skipped sample (non-finite, not after the previous).
  std::optional<msgs::Odometry> addImu(const msgs::ImuSample& sample);
  /// Buffers one LiDAR frame (refusing, with a count, empty, corrupt or out-of-order frames).
  void addLidar(msgs::LidarFrame frame);
  /// Processes every buffered frame that IMU data covers; returns how many were processed.
  int process();

  /// The oldest registered frame not yet taken (at most max_pending_frames are kept).
  std::optional<msgs::RegisteredFrame> takeRegisteredFrame();

  InitStatus initStatus() const { return init_status_; }
  bool initialised() const { return init_status_ != InitStatus::WaitingForStaticImu; }
  const LioStats& stats() const { return stats_; }
  /// Body pose at the end of every processed frame, after its update (the estimated trajectory).
  const std::vector<StampedPose>& trajectory() const { return trajectory_; }
  /// The filter's state and covariance at the end of the last processed frame.
  const NavigationState& state() const { return state_; }
  const StateCovariance& covariance() const { return covariance_; }
  const LocalMap& map() const { return map_; }
  /// Unit the accelerometer was found to report in (meaningful once initialised).
  AccelUnit accelUnit() const { return accel_unit_; }
  const LioConfig& config() const { return config_; }

 private:
  void initialise(const ImuInitialisation& init);
  void processFrame(const msgs::LidarFrame& frame, TimeNs end);
  void propagateFilterTo(TimeNs end);
  void publishRegisteredFrame(const msgs::LidarFrame& frame, TimeNs end, const Pose& propagated_lidar,
                              const Pose& lidar_in_imu);
  void reseedOutput();
  Pose bodyPoseOf(const NavigationState& s) const;
  msgs::Odometry odometryOf(const NavigationState& s, const ImuReading& reading) const;
  ImuReading scaled(const msgs::ImuSample& sample) const;

  LioConfig config_;
  Logger log_;
  Pose imu_in_body_;
  Pose body_in_imu_;
  StaticInitializer initializer_;
  InitStatus init_status_ = InitStatus::WaitingForStaticImu;
  AccelUnit accel_unit_ = AccelUnit::MetresPerSecondSquared;
  TimeNs init_stamp_ = 0;
  double accel_scale_ = 1.0;
  bool warned_not_static_ = false;

  // Inputs.
  std::optional<TimeNs> last_imu_stamp_;
  std::vector<ImuReading> imu_buffer_;  // rescaled readings after the filter's time, in order
  struct PendingFrame {
    msgs::LidarFrame frame;
    TimeNs end = 0;
  };
  std::deque<PendingFrame> pending_;
  std::optional<TimeNs> last_frame_start_;
  std::optional<TimeNs> last_frame_end_;

  // The filter, at the end of the last processed frame.
  NavigationState state_;
  StateCovariance covariance_ = StateCovariance::Identity();
  ImuReading filter_reading_;  // the IMU reading at the filter's time
  bool map_from_prior_ = false;

  // The output propagator: the filter state carried forward to the newest IMU sample.
  NavigationState output_state_;
  ImuReading output_reading_;
  Vec3 output_previous_rate_ = Vec3::Zero();  // bias-corrected rate of the previous sample
  TimeNs output_previous_stamp_ = 0;

  // Per-frame work, kept to reuse its storage.
  ScanTrajectory scan_trajectory_;
  FrameSplit split_;
  std::vector<Vec3> undistorted_;
  std::vector<Vec3> registration_input_;
  std::vector<Vec3> registration_points_;
  std::vector<Vec3f> world_points_;
  VoxelDownsampler downsampler_;
  IteratedUpdate update_;
  LocalMap map_;

  std::deque<msgs::RegisteredFrame> registered_;
  std::vector<StampedPose> trajectory_;
  LioStats stats_;
  bool was_degenerate_ = false;
  bool lidar_silent_ = false;
};

}  // namespace slopenav::lio
