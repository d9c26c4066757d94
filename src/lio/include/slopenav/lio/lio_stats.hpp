#pragma once
// What the odometry counted and measured: every skipped input is counted here (and warned
// about), and the compute times are kept for the benchmarks.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace slopenav::lio {

enum class InitStatus : std::uint8_t {
  WaitingForStaticImu,  ///< collecting a static window (a moving start is refused); no output yet
  Initialised,          ///< from a static window
};

struct LioStats {
  // IMU input.
  std::size_t imu_samples = 0;            ///< accepted
  std::size_t imu_non_finite = 0;         ///< skipped: NaN or infinite values
  std::size_t imu_out_of_order = 0;       ///< skipped: stamp not after the previous one (duplicates too)
  std::size_t imu_gaps = 0;               ///< silences longer than max_imu_gap_s, propagated across
  std::size_t lidar_silences = 0;         ///< times the filter ran on the IMU alone (no frame in time)
  std::size_t init_windows_rejected = 0;  ///< IMU windows turned down as not static (no start yet)

  // LiDAR input.
  std::size_t frames_received = 0;
  std::size_t frames_processed = 0;
  std::size_t frames_before_init = 0;   ///< dropped: started before the IMU was initialised
  std::size_t frames_out_of_order = 0;  ///< dropped: not after the previous frame
  std::size_t frames_late = 0;          ///< dropped: began before the filter's time
  std::size_t frames_corrupt = 0;       ///< dropped: no point, or spanning over max_frame_duration_s
  std::size_t frames_backlog = 0;       ///< dropped: too many frames waiting for IMU data
  std::size_t lidar_gaps = 0;           ///< missing frames detected (a gap between frames)
  std::size_t non_finite_points = 0;    ///< NaN or infinite points, skipped
  std::size_t frames_with_non_finite_points = 0;
  std::size_t invalid_returns = 0;              ///< points at the origin, passed through to mapping
  std::size_t registered_frames_discarded = 0;  ///< output frames nobody took in time

  // Filter.
  std::size_t updates = 0;                ///< measurement updates applied
  std::size_t updates_skipped = 0;        ///< too few residuals: propagated only
  std::size_t updates_not_converged = 0;  ///< stopped at max_iterations
  std::size_t degenerate_updates = 0;     ///< position information below the threshold
  std::size_t iterations = 0;
  std::size_t associations = 0;
  std::size_t searches = 0;                    ///< nearest-neighbour searches
  double last_min_position_information = 0.0;  ///< 1/m^2
  double last_min_attitude_information = 0.0;  ///< 1/rad^2
  std::size_t registered_points = 0;           ///< downsampled points of the last frame
  std::size_t registered_points_total = 0;     ///< downsampled points, over all processed frames

  // Map.
  std::size_t map_points = 0;
  std::size_t map_moves = 0;
  std::size_t map_points_deleted = 0;

  // Compute time, milliseconds: one entry per processed frame / per odometry output. scan_ms is
  // the whole frame; registration_ms its measurement update; map_ms its map maintenance (cube
  // move and insertion).
  std::vector<double> scan_ms;
  std::vector<double> registration_ms;
  std::vector<double> map_ms;
  std::vector<double> odometry_latency_ms;

  std::size_t framesDropped() const {
    return frames_before_init + frames_out_of_order + frames_late + frames_corrupt + frames_backlog;
  }
};

}  // namespace slopenav::lio
