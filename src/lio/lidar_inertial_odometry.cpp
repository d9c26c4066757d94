#include "slopenav/lio/lidar_inertial_odometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "slopenav/common/stopwatch.hpp"

namespace slopenav::lio {

namespace {

// Repeated input problems are logged at their 1st, 10th, 100th, ... occurrence, so that a
// persistent fault is visible without flooding the log; the stats hold the exact counts.
bool worthLogging(std::size_t count) {
  while (count >= 10 && count % 10 == 0) count /= 10;
  return count == 1;
}

const char* unitName(AccelUnit unit) { return unit == AccelUnit::StandardGravity ? "g" : "m/s^2"; }

}  // namespace

LidarInertialOdometry::LidarInertialOdometry(const LioConfig& config, Logger log)
    : config_(config),
      log_(std::move(log)),
      imu_in_body_(config.extrinsics.imuInBody()),
      body_in_imu_(imu_in_body_.inverse()),
      initializer_(config.initialisation),
      update_(config.registration),
      map_(config.map, config.kdtree) {}

void LidarInertialOdometry::loadPriorMap(const std::vector<Vec3f>& world_points) {
  if (!trajectory_.empty())
    throw std::logic_error("LidarInertialOdometry: a prior map must be loaded before the first frame");
  if (world_points.empty()) return;
  Vec3 centre = Vec3::Zero();
  for (const auto& p : world_points) centre += p.cast<double>();
  map_.followSensor(centre / static_cast<double>(world_points.size()));
  map_.insert(world_points);
  map_from_prior_ = !map_.empty();
  stats_.map_points = map_.size();
}

ImuReading LidarInertialOdometry::scaled(const msgs::ImuSample& sample) const {
  return {sample.stamp, sample.angular_velocity, sample.linear_acceleration * accel_scale_};
}

std::optional<msgs::Odometry> LidarInertialOdometry::addImu(const msgs::ImuSample& sample) {
  const Stopwatch latency;
  if (!allFinite(sample.angular_velocity) || !allFinite(sample.linear_acceleration)) {
    if (worthLogging(++stats_.imu_non_finite)) {
      log_.warn("lio: skipped an IMU sample with non-finite values at t={} ns ({} so far)", sample.stamp,
                stats_.imu_non_finite);
    }
    return std::nullopt;
  }
  if (last_imu_stamp_ && sample.stamp <= *last_imu_stamp_) {
    if (worthLogging(++stats_.imu_out_of_order)) {
      log_.warn("lio: skipped an IMU sample at t={} ns, not after the previous one at {} ns ({} so far)",
                sample.stamp, *last_imu_stamp_, stats_.imu_out_of_order);
    }
    return std::nullopt;
  }
  if (last_imu_stamp_ && toSeconds(sample.stamp - *last_imu_stamp_) > config_.input.max_imu_gap_s) {
    ++stats_.imu_gaps;
    log_.warn("lio: no IMU data for {:.3f} s before t={} ns; propagating across the gap ({} gaps so far)",
              toSeconds(sample.stamp - *last_imu_stamp_), sample.stamp, stats_.imu_gaps);
  }
  last_imu_stamp_ = sample.stamp;
  ++stats_.imu_samples;

  if (!initialised()) {
    const auto init = initializer_.add(sample);
    stats_.init_windows_rejected = initializer_.rejectedWindows();
    if (!init) {
      if (stats_.init_windows_rejected > 0 && !warned_not_static_) {
        warned_not_static_ = true;
        log_.warn(
            "lio: the IMU is not static at t={} ns; no start until it is (a moving start tilts the "
            "whole estimate)",
            sample.stamp);
      }
      return std::nullopt;
    }
    initialise(*init);
  } else {
    const ImuReading reading = scaled(sample);
    imu_buffer_.push_back(reading);
    integrate(output_state_, output_reading_, reading);
    output_reading_ = reading;
    const TimeNs latency = fromSeconds(config_.input.max_lidar_latency_s);
    if (pending_.empty() && reading.stamp - filter_reading_.stamp > latency) {
      if (!lidar_silent_) {
        lidar_silent_ = true;
        ++stats_.lidar_silences;
        log_.warn("lio: no LiDAR frame for {:.2f} s at t={} ns: propagating on the IMU alone",
                  toSeconds(reading.stamp - filter_reading_.stamp), reading.stamp);
      }
      propagateFilterTo(reading.stamp - latency);
    }
  }
  const msgs::Odometry odometry = odometryOf(output_state_, output_reading_);
  output_previous_rate_ = output_reading_.angular_velocity - output_state_.gyro_bias;
  output_previous_stamp_ = output_reading_.stamp;
  stats_.odometry_latency_ms.push_back(latency.elapsedMs());
  return odometry;
}

void LidarInertialOdometry::initialise(const ImuInitialisation& init) {
  init_stamp_ = init.stamp;
  accel_scale_ = init.accel_scale;
  accel_unit_ = init.unit;
  init_status_ = InitStatus::Initialised;

  // Body attitude: "up" measured by the IMU becomes world z, heading as configured.
  const Vec3 up_in_body = imu_in_body_.rotate(init.up_in_imu);
  const Quat tilt = Quat::FromTwoVectors(up_in_body, Vec3::UnitZ());
  const Quat body_attitude = (yawRotation(config_.initial_state.body_yaw - yawOf(tilt)) * tilt).normalized();
  const Pose imu = Pose{config_.initial_state.body_position, body_attitude}.compose(imu_in_body_);
  const Pose lidar_in_imu = config_.extrinsics.imu_in_lidar.inverse();

  state_ = NavigationState{};
  state_.position = imu.position;
  state_.attitude = imu.orientation;
  state_.lidar_rotation = lidar_in_imu.orientation;
  state_.lidar_position = lidar_in_imu.position;
  state_.gyro_bias = init.gyro_bias;

  const auto& v = config_.initial_state;
  const bool ext = config_.registration.estimate_extrinsic;
  ErrorState variances;
  variances << Vec3::Constant(v.position_variance), Vec3::Constant(v.attitude_variance),
      Vec3::Constant(ext ? v.lidar_rotation_variance : 0.0),
      Vec3::Constant(ext ? v.lidar_position_variance : 0.0), Vec3::Constant(v.velocity_variance),
      Vec3::Constant(v.gyro_bias_variance), Vec3::Constant(v.accel_bias_variance),
      Eigen::Vector2d::Constant(v.gravity_variance);
  covariance_ = variances.asDiagonal();

  filter_reading_ = init.last_reading;
  output_state_ = state_;
  output_reading_ = init.last_reading;
  output_previous_rate_ = init.last_reading.angular_velocity - state_.gyro_bias;
  output_previous_stamp_ = init.stamp;

  log_.info(
      "lio: initialised at t={} ns from a static IMU (accelerometer in {}, scale {:.5f}, gyro bias "
      "[{:.4f} {:.4f} {:.4f}] rad/s)",
      init.stamp, unitName(init.unit), init.accel_scale, init.gyro_bias.x(), init.gyro_bias.y(),
      init.gyro_bias.z());
  // Frames that began before this moment have no IMU state to be undistorted with.
  while (!pending_.empty() && pending_.front().frame.timebase_ns < init.stamp) {
    pending_.pop_front();
    ++stats_.frames_before_init;
  }
  if (stats_.frames_before_init > 0) {
    log_.info("lio: dropped {} frame(s) received before initialisation", stats_.frames_before_init);
  }
}

void LidarInertialOdometry::addLidar(msgs::LidarFrame frame) {
  ++stats_.frames_received;
  if (frame.points.empty()) {
    ++stats_.frames_corrupt;
    log_.warn("lio: dropped an empty LiDAR frame at t={} ns", frame.timebase_ns);
    return;
  }
  const TimeNs end = frameEndTime(frame);
  if (toSeconds(end - frame.timebase_ns) > config_.input.max_frame_duration_s) {
    ++stats_.frames_corrupt;
    log_.warn("lio: dropped a LiDAR frame at t={} ns spanning {:.3f} s (more than {:.3f} s)",
              frame.timebase_ns, toSeconds(end - frame.timebase_ns), config_.input.max_frame_duration_s);
    return;
  }
  if (last_frame_start_ && (frame.timebase_ns <= *last_frame_start_ || end <= *last_frame_end_)) {
    if (worthLogging(++stats_.frames_out_of_order)) {
      log_.warn("lio: dropped a LiDAR frame at t={} ns, not after the previous one at {} ns ({} so far)",
                frame.timebase_ns, *last_frame_start_, stats_.frames_out_of_order);
    }
    return;
  }
  if (last_frame_start_) {
    // Consecutive frames tile time; a silence longer than half a frame more means frames were lost.
    const TimeNs previous_duration = *last_frame_end_ - *last_frame_start_;
    if (frame.timebase_ns - *last_frame_end_ > previous_duration / 2 + 1) {
      ++stats_.lidar_gaps;
      log_.warn("lio: {:.3f} s without LiDAR frames before t={} ns; propagating on the IMU ({} gaps so far)",
                toSeconds(frame.timebase_ns - *last_frame_end_), frame.timebase_ns, stats_.lidar_gaps);
    }
  }
  last_frame_start_ = frame.timebase_ns;
  last_frame_end_ = end;
  if (initialised() && frame.timebase_ns < init_stamp_) {
    ++stats_.frames_before_init;
    return;
  }
  if (initialised() && frame.timebase_ns < filter_reading_.stamp) {
    if (worthLogging(++stats_.frames_late)) {
      log_.warn("lio: dropped a LiDAR frame at t={} ns that began before the filter's time {} ns ({} so far)",
                frame.timebase_ns, filter_reading_.stamp, stats_.frames_late);
    }
    return;
  }
  pending_.push_back({std::move(frame), end});
  if (pending_.size() > static_cast<std::size_t>(config_.input.max_pending_frames)) {
    const bool waiting_for_init = !initialised();
    pending_.pop_front();
    if (waiting_for_init) {
      ++stats_.frames_before_init;
    } else if (worthLogging(++stats_.frames_backlog)) {
      log_.warn("lio: more than {} frames wait for IMU data; dropped the oldest ({} so far)",
                config_.input.max_pending_frames, stats_.frames_backlog);
    }
  }
}

int LidarInertialOdometry::process() {
  int processed = 0;
  while (initialised() && !pending_.empty()) {
    const TimeNs end = pending_.front().end;
    if (imu_buffer_.empty() || imu_buffer_.back().stamp < end) break;
    const PendingFrame pending = std::move(pending_.front());
    pending_.pop_front();
    processFrame(pending.frame, end);
    ++processed;
  }
  return processed;
}

void LidarInertialOdometry::propagateFilterTo(TimeNs end) {
  scan_trajectory_.clear();
  const auto step = [this](const ImuReading& b) {
    const Vec3 gravity = state_.gravity;
    const ImuInterval interval = integrate(state_, filter_reading_, b);
    propagateCovariance(covariance_, interval, gravity, config_.imu_noise);
    scan_trajectory_.append(interval);
    filter_reading_ = b;
  };
  std::size_t used = 0;
  while (used < imu_buffer_.size() && imu_buffer_[used].stamp <= end) step(imu_buffer_[used++]);
  if (filter_reading_.stamp < end) step(interpolateReading(filter_reading_, imu_buffer_[used], end));
  imu_buffer_.erase(imu_buffer_.begin(), imu_buffer_.begin() + static_cast<std::ptrdiff_t>(used));
  if (scan_trajectory_.empty()) {
    // A frame ending exactly at the filter's time: an interval of zero length at the state.
    ImuInterval still;
    still.start = still.end = end;
    still.position = state_.position;
    still.attitude = state_.attitude;
    still.velocity = state_.velocity;
    scan_trajectory_.append(still);
  }
}

void LidarInertialOdometry::processFrame(const msgs::LidarFrame& frame, TimeNs end) {
  const Stopwatch scan_time;
  propagateFilterTo(end);

  splitFrame(frame, split_);
  stats_.invalid_returns += split_.invalid.size();
  if (split_.non_finite > 0) {
    stats_.non_finite_points += split_.non_finite;
    if (worthLogging(++stats_.frames_with_non_finite_points)) {
      log_.warn("lio: skipped {} non-finite point(s) in the frame at t={} ns ({} points in {} frames so far)",
                split_.non_finite, frame.timebase_ns, stats_.non_finite_points,
                stats_.frames_with_non_finite_points);
    }
  }
  const Pose lidar_in_imu = state_.lidarInImu();
  undistortToScanEnd(scan_trajectory_, lidar_in_imu, split_.valid, undistorted_);

  registration_input_.clear();
  const double blind_squared = config_.scan.blind_distance * config_.scan.blind_distance;
  for (const Vec3& p : undistorted_) {
    if (p.squaredNorm() >= blind_squared) registration_input_.push_back(p);
  }
  downsampler_.downsample(registration_input_, config_.scan.voxel, registration_points_);
  stats_.registered_points = registration_points_.size();
  stats_.registered_points_total += registration_points_.size();

  const Pose propagated_lidar = state_.lidarPose();
  Stopwatch stage;
  stats_.map_points_deleted += map_.followSensor(propagated_lidar.position);
  double map_ms = stage.elapsedMs();
  const bool first_frame = trajectory_.empty() && !map_from_prior_;
  bool updated = false;
  stage.restart();
  if (!first_frame) {
    const UpdateReport report = update_.update(state_, covariance_, registration_points_, map_.tree());
    stats_.iterations += static_cast<std::size_t>(report.iterations);
    stats_.associations += static_cast<std::size_t>(report.associations);
    stats_.searches += report.searches;
    if (!report.applied) {
      ++stats_.updates_skipped;
      log_.warn("lio: only {} valid residual(s) in the frame at t={} ns (need {}): IMU propagation only",
                report.residuals, frame.timebase_ns, config_.registration.min_residuals);
    } else {
      ++stats_.updates;
      updated = true;
      if (!report.converged) ++stats_.updates_not_converged;
      stats_.last_min_position_information = report.min_position_information;
      stats_.last_min_attitude_information = report.min_attitude_information;
      const bool degenerate = report.min_position_information < config_.degenerate_position_information;
      if (degenerate) ++stats_.degenerate_updates;
      if (degenerate && !was_degenerate_) {
        log_.warn(
            "lio: degenerate view at t={} ns (smallest position information {:.3g} 1/m^2): the "
            "position may drift along the unconstrained direction",
            end, report.min_position_information);
      }
      was_degenerate_ = degenerate;
    }
  }

  stats_.registration_ms.push_back(stage.elapsedMs());

  // The map grows with the downsampled scan placed by the updated state.
  stage.restart();
  const Pose lidar = state_.lidarPose();
  world_points_.clear();
  for (const Vec3& p : registration_points_) world_points_.push_back(lidar.apply(p).cast<float>());
  map_.insert(world_points_, updated ? &update_.neighbours() : nullptr);
  stats_.map_points = map_.size();
  stats_.map_moves = map_.moves();
  stats_.map_ms.push_back(map_ms + stage.elapsedMs());

  trajectory_.push_back({end, bodyPoseOf(state_)});
  publishRegisteredFrame(frame, end, propagated_lidar, lidar_in_imu);
  reseedOutput();
  lidar_silent_ = false;
  ++stats_.frames_processed;
  stats_.scan_ms.push_back(scan_time.elapsedMs());
}

void LidarInertialOdometry::publishRegisteredFrame(const msgs::LidarFrame& frame, TimeNs end,
                                                   const Pose& propagated_lidar, const Pose& lidar_in_imu) {
  msgs::RegisteredFrame out;
  out.timebase_ns = frame.timebase_ns;
  out.stamp = end;
  out.source = msgs::OdometrySource::Lio;
  const Pose lidar = state_.lidarPose();
  // The update moves the whole frame rigidly: the motion within the frame is the propagated one.
  const Pose correction = lidar.compose(propagated_lidar.inverse());
  const auto& intervals = scan_trajectory_.intervals();
  out.sensor_trajectory.reserve(intervals.size() + 2);
  const auto sensorAt = [&](TimeNs t) {
    return correction.compose(scan_trajectory_.imuPoseAt(t).compose(lidar_in_imu));
  };
  if (frame.timebase_ns < intervals.front().start)
    out.sensor_trajectory.push_back({frame.timebase_ns, sensorAt(frame.timebase_ns)});
  for (const auto& in : intervals) out.sensor_trajectory.push_back({in.start, sensorAt(in.start)});
  out.sensor_trajectory.push_back({end, lidar});

  out.points.reserve(undistorted_.size());
  for (std::size_t i = 0; i < undistorted_.size(); ++i) {
    out.points.push_back({lidar.apply(undistorted_[i]).cast<float>(), split_.valid[i].offset_time_ns});
  }
  out.invalid = split_.invalid;
  registered_.push_back(std::move(out));
  // A consumer that stopped taking frames must not make the odometry grow without bound.
  while (registered_.size() > static_cast<std::size_t>(config_.input.max_pending_frames)) {
    registered_.pop_front();
    ++stats_.registered_frames_discarded;
  }
}

void LidarInertialOdometry::reseedOutput() {
  output_state_ = state_;
  output_reading_ = filter_reading_;
  for (const ImuReading& r : imu_buffer_) {
    integrate(output_state_, output_reading_, r);
    output_reading_ = r;
  }
}

std::optional<msgs::RegisteredFrame> LidarInertialOdometry::takeRegisteredFrame() {
  if (registered_.empty()) return std::nullopt;
  msgs::RegisteredFrame f = std::move(registered_.front());
  registered_.pop_front();
  return f;
}

Pose LidarInertialOdometry::bodyPoseOf(const NavigationState& s) const {
  return s.imuPose().compose(body_in_imu_);
}

msgs::Odometry LidarInertialOdometry::odometryOf(const NavigationState& s, const ImuReading& reading) const {
  msgs::Odometry odom;
  odom.stamp = reading.stamp;
  odom.source = msgs::OdometrySource::Lio;
  const Pose body = bodyPoseOf(s);
  odom.position = body.position;
  odom.orientation = body.orientation;
  const Vec3 rate = reading.angular_velocity - s.gyro_bias;  // IMU frame
  const double dt = toSeconds(reading.stamp - output_previous_stamp_);
  const Vec3 angular_acceleration = dt > 0.0 ? Vec3((rate - output_previous_rate_) / dt) : Vec3(Vec3::Zero());
  // The body origin sits at lever arm r from the IMU: v_b = v + R (w x r) and
  // a_b = a + R (dw/dt x r + w x (w x r)).
  const Vec3 lever = body_in_imu_.position;
  odom.velocity = s.velocity + s.attitude * rate.cross(lever);
  const Vec3 imu_acceleration = s.attitude * (reading.specific_force - s.accel_bias) + s.gravity;
  odom.acceleration =
      imu_acceleration + s.attitude * (angular_acceleration.cross(lever) + rate.cross(rate.cross(lever)));
  odom.angular_velocity = imu_in_body_.rotate(rate);
  odom.degeneracy = stats_.last_min_position_information;
  return odom;
}

}  // namespace slopenav::lio
