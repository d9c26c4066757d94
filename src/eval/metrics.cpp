#include "slopenav/eval/metrics.hpp"

#include <Eigen/SVD>
#include <algorithm>

#include "slopenav/common/stats.hpp"
#include "slopenav/world/object_kind.hpp"

namespace slopenav::eval {

Pose alignTrajectories(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& estimate,
                       std::size_t begin, std::size_t end) {
  end = std::min({end, truth.size(), estimate.size()});
  if (end <= begin) return {};
  Vec3 mean_t = Vec3::Zero(), mean_e = Vec3::Zero();
  for (std::size_t i = begin; i < end; ++i) {
    mean_t += truth[i].pose.position;
    mean_e += estimate[i].pose.position;
  }
  const double n = static_cast<double>(end - begin);
  mean_t /= n;
  mean_e /= n;
  Mat3 h = Mat3::Zero();
  for (std::size_t i = begin; i < end; ++i) {
    h += (estimate[i].pose.position - mean_e) * (truth[i].pose.position - mean_t).transpose();
  }
  const Eigen::JacobiSVD<Mat3> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 d = Mat3::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  Mat3 r = svd.matrixV() * d * svd.matrixU().transpose();
  // A trajectory that hardly moves does not fix a rotation: keep the orientations' relation.
  if (h.norm() < 1e-9)
    r = (truth[begin].pose.orientation * estimate[begin].pose.orientation.conjugate()).toRotationMatrix();
  return {mean_t - r * mean_e, Quat(r).normalized()};
}

TrajectoryError trajectoryError(const std::vector<StampedPose>& truth,
                                const std::vector<StampedPose>& estimate) {
  TrajectoryError e;
  e.pairs = std::min(truth.size(), estimate.size());
  if (e.pairs < 2) return e;
  const Pose all = alignTrajectories(truth, estimate, 0, e.pairs);
  double sum = 0.0, length = 0.0;
  for (std::size_t i = 0; i < e.pairs; ++i) {
    sum += (all.apply(estimate[i].pose.position) - truth[i].pose.position).squaredNorm();
    if (i > 0) length += (truth[i].pose.position - truth[i - 1].pose.position).norm();
  }
  e.ate_rmse_m = std::sqrt(sum / static_cast<double>(e.pairs));
  const std::size_t head = std::max<std::size_t>(2, e.pairs / 10);
  const Pose start = alignTrajectories(truth, estimate, 0, head);
  if (length > 1.0) {
    e.drift_percent =
        100.0 * (start.apply(estimate.back().pose.position) - truth.back().pose.position).norm() / length;
  }
  // The first pose anchors position and heading; roll and pitch stay the estimate's own.
  const Quat heading = yawRotation(yawOf(truth[0].pose.orientation) - yawOf(estimate[0].pose.orientation));
  const Pose anchor{truth[0].pose.position - heading * estimate[0].pose.position, heading};
  e.unaligned_max_error_m = 0.0;
  for (std::size_t i = 0; i < e.pairs; ++i) {
    const double error = (anchor.apply(estimate[i].pose.position) - truth[i].pose.position).norm();
    e.unaligned_max_error_m = std::max(e.unaligned_max_error_m, error);
    e.unaligned_final_error_m = error;
  }
  return e;
}

StickFollowing stickFollowing(const std::vector<SeriesSample>& series, double free_distance) {
  StickFollowing f;
  std::vector<double> ratios, errors;
  for (const auto& s : series) {
    const double asked = s.stick_velocity.norm();
    if (asked < 0.2 || s.cause != nav::FallbackCause::None || !(s.d_min > free_distance)) continue;
    ratios.push_back(s.velocity.dot(s.stick_velocity / asked) / asked);
    errors.push_back((s.velocity - s.stick_velocity).norm());
  }
  f.samples = ratios.size();
  if (!ratios.empty()) {
    f.median_speed_ratio = median(ratios);
    f.velocity_rms_error_mps = rms(errors);
  }
  return f;
}

double timeHoveringAgainstStick(const std::vector<SeriesSample>& series, double series_period_s,
                                HoverAgainstStick which) {
  double stuck = 0.0;
  for (const auto& s : series) {
    const bool counted = which == HoverAgainstStick::Any || s.commanded_direction_clear;
    if (s.stick_velocity.norm() >= 0.3 && s.velocity.norm() < 0.15 && counted) stuck += series_period_s;
  }
  return stuck;
}

namespace {

nlohmann::json timingJson(const StreamingSummary& samples) {
  const Summary s = samples.summary();
  return {{"count", s.count}, {"median", s.median}, {"p99", s.p99}, {"mean", s.mean}, {"max", s.max}};
}

// JSON has no infinity: a distance nobody came close to is null.
nlohmann::json finiteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json summaryOf(const FlightRecord& record, const SummaryContext& context) {
  nlohmann::json collisions = nlohmann::json::array();
  for (const auto& c : record.contacts) {
    collisions.push_back({{"time_s", toSeconds(c.time)},
                          {"kind", world::toString(c.kind)},
                          {"position", {c.drone_position.x(), c.drone_position.y(), c.drone_position.z()}}});
  }
  const TrajectoryError error = trajectoryError(record.truth_at_estimates, record.estimated_trajectory);
  const StickFollowing following = stickFollowing(record.series, context.avoidance_distance_m + 1.0);
  nlohmann::json j = {
      {"scenario", context.scenario},
      {"assistant", record.assistant},
      {"seed", context.seed},
      {"odometry_source", context.odometry_source},
      {"avoidance_distance_m", context.avoidance_distance_m},
      {"unknown_inflation_m", finiteOrNull(context.unknown_inflation_m)},
      {"drone_size_m", context.drone_size_m},
      {"collisions", {{"count", record.contacts.size()}, {"events", collisions}}},
      {"min_clearance_m", finiteOrNull(record.min_clearance)},
      {"d_min_m", finiteOrNull(record.min_centre_distance)},
      {"trajectory_length_m", record.trajectory_length},
      {"flight_time_s", record.flight_time_s},
      {"max_speed_mps", record.max_speed},
      {"battery_used_percent", record.battery_used_percent},
      {"ate_rmse_m", finiteOrNull(error.ate_rmse_m)},
      {"drift_percent", finiteOrNull(error.drift_percent)},
      {"unaligned_error_m",
       {{"max", finiteOrNull(error.unaligned_max_error_m)},
        {"final", finiteOrNull(error.unaligned_final_error_m)}}},
      {"airborne_at_s",
       record.airborne_at_s >= 0.0 ? nlohmann::json(record.airborne_at_s) : nlohmann::json(nullptr)},
      {"pilot_command_following",
       {{"samples", following.samples},
        {"median_speed_ratio", finiteOrNull(following.median_speed_ratio)},
        {"velocity_rms_error_mps", finiteOrNull(following.velocity_rms_error_mps)}}},
      {"time_stuck_against_clear_corridor_s", timeHoveringAgainstStick(record.series, context.series_period_s,
                                                                       HoverAgainstStick::ClearCorridorOnly)},
      {"time_hovering_against_stick_s",
       timeHoveringAgainstStick(record.series, context.series_period_s, HoverAgainstStick::Any)},
      {"manual_mode_s",
       static_cast<double>(std::count_if(record.series.begin(), record.series.end(),
                                         [](const SeriesSample& s) { return s.pilot_manual; })) *
           context.series_period_s},
      {"route_progress",
       record.waypoints_total ? static_cast<double>(record.waypoints_reached) / record.waypoints_total : 1.0},
  };
  nlohmann::json fallbacks = nlohmann::json::object(), fallback_time = nlohmann::json::object();
  if (context.stack) {
    const auto& f = context.stack->fallbacks();
    const double tick_s = 1.0 / context.stack->config().settings.mpc_rate_hz;
    nlohmann::json ground_wait = nlohmann::json::object();
    for (std::size_t c = 1; c < nav::kFallbackCauseCount; ++c) {
      const char* name = nav::toString(static_cast<nav::FallbackCause>(c));
      fallbacks[name] = f.episodes[c];
      fallback_time[name] = static_cast<double>(f.ticks[c]) * tick_s;
      if (f.ground_wait_ticks[c] > 0)
        ground_wait[name] = static_cast<double>(f.ground_wait_ticks[c]) * tick_s;
    }
    j["ground_wait_s"] = ground_wait;
    const nav::NavigationStack& stack = *context.stack;
    j["takeoff"] = {
        {"start_s", stack.takeoffStart() >= 0 ? nlohmann::json(toSeconds(stack.takeoffStart())) : nullptr},
        {"end_s", stack.takeoffEnd() >= 0 ? nlohmann::json(toSeconds(stack.takeoffEnd())) : nullptr}};
    j["planning_failures"] = f.planning_failures;
    const auto& t = context.stack->timings();
    j["compute_ms"] = {{"lio_imu", timingJson(t.lio_imu)},
                       {"lio_scan", timingJson(t.lio_scan)},
                       {"map", timingJson(t.map)},
                       {"frontend", timingJson(t.frontend)},
                       {"mpc", timingJson(t.mpc)}};
  }
  j["fallbacks"] = fallbacks;
  j["fallback_time_s"] = fallback_time;
  return j;
}

}  // namespace slopenav::eval
