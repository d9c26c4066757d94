#pragma once
// Truth-side metrics of a flight, and its summary.json.

#include <limits>
#include <nlohmann/json.hpp>

#include "slopenav/eval/flight_record.hpp"
#include "slopenav/nav/navigation_stack.hpp"

namespace slopenav::eval {

struct TrajectoryError {
  std::size_t pairs = 0;
  double ate_rmse_m = std::numeric_limits<double>::quiet_NaN();  ///< after SE(3) alignment
  /// Error at the end of the flight after aligning on its first tenth, per metre flown.
  double drift_percent = std::numeric_limits<double>::quiet_NaN();
  /// Without any fitted alignment: the estimate placed on the truth by its first pose's position
  /// and heading only (what a user knows of the estimate's frame), so that a frame tilted at the
  /// start or a wandering estimate shows in full. The largest and the last position error, m.
  double unaligned_max_error_m = std::numeric_limits<double>::quiet_NaN();
  double unaligned_final_error_m = std::numeric_limits<double>::quiet_NaN();
};

/// Rigid alignment (rotation + translation, Umeyama without scale) of `estimate` onto `truth`,
/// paired by index, over [begin, end): maps an estimated position into the truth's frame.
Pose alignTrajectories(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& estimate,
                       std::size_t begin, std::size_t end);

/// ATE and drift of an estimated trajectory against the truth (paired by index).
TrajectoryError trajectoryError(const std::vector<StampedPose>& truth,
                                const std::vector<StampedPose>& estimate);

struct StickFollowing {
  std::size_t samples = 0;  ///< series samples where the stick asked for motion and nothing constrained it
  double median_speed_ratio = std::numeric_limits<double>::quiet_NaN();  ///< flown along the stick / asked
  double velocity_rms_error_mps = std::numeric_limits<double>::quiet_NaN();
};

/// How closely the flown velocity followed the stick where it was safe: stick speed above
/// 0.2 m/s, no fallback, and the centre farther than `free_distance` from every obstacle.
StickFollowing stickFollowing(const std::vector<SeriesSample>& series, double free_distance);

/// Which hovering time against the stick to count.
enum class HoverAgainstStick { Any, ClearCorridorOnly };
/// Seconds spent hovering (below 0.15 m/s) while the stick asked for at least 0.3 m/s; with
/// ClearCorridorOnly, only where the body fitted for 2 m along the stick's direction.
double timeHoveringAgainstStick(const std::vector<SeriesSample>& series, double series_period_s,
                                HoverAgainstStick which);

/// Inputs of the summary that are not in the record.
struct SummaryContext {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string odometry_source = "lio";
  double avoidance_distance_m = 0.0;
  /// The map's unknown inflation radius; not a number where there is no map (the baseline).
  double unknown_inflation_m = std::numeric_limits<double>::quiet_NaN();
  double drone_size_m = 0.0;
  double series_period_s = 0.1;
  const nav::NavigationStack* stack = nullptr;  ///< ours: fallbacks and compute times
};

nlohmann::json summaryOf(const FlightRecord& record, const SummaryContext& context);

}  // namespace slopenav::eval
