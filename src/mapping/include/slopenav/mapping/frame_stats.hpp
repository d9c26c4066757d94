#pragma once
// What one frame did to the map: points used and skipped by cause, the fate of the invalid
// returns, cells touched, sliding, and where the compute time went.

#include <cstddef>
#include <string_view>

#include "slopenav/common/time.hpp"

namespace slopenav::mapping {

/// Why a whole frame was rejected (the map is left untouched).
enum class FrameRejection {
  None,
  EmptyTrajectory,     ///< no sensor pose, so no ray origin
  InvalidPose,         ///< NaN / inf in a pose, or an orientation that is not a unit quaternion
  AbsurdTrajectory,    ///< a sensor position beyond +-1e6 m
  UnsortedTrajectory,  ///< poses not in time order
};
std::string_view toString(FrameRejection rejection);

/// Compute time per stage, milliseconds (measured with Stopwatch, never used for decisions).
struct FrameTimes {
  double sliding_ms = 0.0;          ///< window motion, with its counter maintenance
  double ray_casting_ms = 0.0;      ///< valid points: traversal, hit/miss marks, log-odds
  double infinite_points_ms = 0.0;  ///< beam recovery, blind check, infinite rays, log-odds
  double inflation_ms = 0.0;        ///< N_occ / N_unk updates of the frame's state changes
  double frontiers_ms = 0.0;        ///< N_f updates of the frame's state changes
  double total_ms = 0.0;
};

struct FrameStats {
  TimeNs stamp = 0;
  FrameRejection rejection = FrameRejection::None;

  // Valid points.
  std::size_t points_received = 0;
  std::size_t points_used = 0;            ///< cast as rays (including the two kinds below)
  std::size_t points_beyond_range = 0;    ///< used: cleared up to range_max, no hit
  std::size_t points_outside_window = 0;  ///< used: cleared inside the window, no hit
  std::size_t skipped_non_finite = 0;     ///< NaN or inf coordinates
  std::size_t skipped_absurd = 0;         ///< farther than sanity_distance from the ray origin
  std::size_t skipped_too_close = 0;      ///< closer than range_min to the ray origin

  // Invalid returns.
  std::size_t invalid_received = 0;
  std::size_t infinite_points = 0;   ///< no Occupied cell within blind_check_range: cast free
  std::size_t blind_points = 0;      ///< an Occupied cell within blind_check_range: discarded
  std::size_t invalid_ignored = 0;   ///< infinite-point ray casting switched off
  std::size_t invalid_bad_line = 0;  ///< line not in the scan pattern: skipped

  // Map changes.
  std::size_t cells_traversed = 0;     ///< cell visits of the rays' exact traversals
  std::size_t bricks_passed_over = 0;  ///< 4x4x4 bricks a ray crossed with every cell at the free
                                       ///< clamp or already updated in the frame
  std::size_t cells_updated = 0;       ///< cells that received one hit or one miss (not those at
                                       ///< the free clamp, which a miss would leave unchanged)
  std::size_t cells_hit = 0;
  std::size_t state_changes = 0;  ///< cells whose Occupied / Unknown / Free state changed
  int slabs_slid = 0;
  bool map_reset = false;  ///< the sensor left the window: the map was cleared and re-centred

  FrameTimes time;
};

}  // namespace slopenav::mapping
