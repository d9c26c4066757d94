#include "qp_bench.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "slopenav/common/rng.hpp"
#include "slopenav/common/stats.hpp"
#include "slopenav/common/stopwatch.hpp"
#include "slopenav/qp/ipopt_reference.hpp"

namespace slopenav::bench {

namespace {

using control::Command;
using control::KinematicState;
using msgs::Corridor;
using msgs::Halfspace;

constexpr double kTickS = 0.01;          // the MPC runs at 100 Hz
constexpr int kPlanEveryTicks = 10;      // path and corridor at 10 Hz
constexpr double kFlightHeight = 1.2;    // m above the ground
const Vec3 kCorridorBox(1.5, 1.5, 1.0);  // half sizes of the corridor's local box
constexpr double kDroneRadius = 0.3;     // the corridor is shrunk by this
constexpr int kMaxFaces = 20;
constexpr double kLookAhead = 1.5;  // s, joystick goal = position + direction * speed * look-ahead

/// Obstacle points: tree trunks (vertical cylinders) and foliage (scattered points) in front of a
/// barrier (a wall).
std::vector<Vec3> makeForest(Rng& rng, const QpBenchOptions& options) {
  std::vector<Vec3> points;
  while (static_cast<int>(points.size()) < options.foliage_points) {
    const Vec3 p(rng.uniform(1.0, options.barrier_distance_m), rng.uniform(-4.0, 4.0), rng.uniform(0.0, 3.0));
    if (std::abs(p.y()) < 0.6 && std::abs(p.z() - kFlightHeight) < 0.6) continue;  // a lane to fly along
    points.push_back(p);
  }
  for (int t = 0; t < options.trees; ++t) {
    const Vec3 centre(rng.uniform(1.5, options.barrier_distance_m - 0.5), rng.uniform(-4.0, 4.0), 0.0);
    if (centre.x() < 3.0 && std::abs(centre.y()) < 0.8) continue;  // keep the start free
    const double radius = rng.uniform(0.08, 0.2);
    for (int k = 0; k < 12; ++k) {
      const double angle = 2.0 * kPi * k / 12.0;
      for (double z = 0.0; z <= 3.0; z += 0.25) {
        points.emplace_back(centre.x() + radius * std::cos(angle), centre.y() + radius * std::sin(angle), z);
      }
    }
  }
  for (double y = -5.0; y <= 5.0; y += 0.2) {
    for (double z = 0.0; z <= 3.0; z += 0.2) points.emplace_back(options.barrier_distance_m, y, z);
  }
  return points;
}

/// A corridor in the style of the frontend's: the local box, then greedily the tangent plane of
/// the nearest obstacle point still inside, shrunk by the drone's radius.
Corridor buildCorridor(const std::vector<Vec3>& obstacles, const Vec3& seed, TimeNs stamp) {
  Corridor corridor;
  corridor.stamp = stamp;
  corridor.seed = seed;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 n = Vec3::Zero();
    n[axis] = 1.0;
    corridor.faces.push_back({n, seed[axis] + kCorridorBox[axis] - kDroneRadius});
    corridor.faces.push_back({-n, -(seed[axis] - kCorridorBox[axis]) - kDroneRadius});
  }
  std::vector<std::pair<double, Vec3>> near;
  for (const Vec3& o : obstacles) {
    if (((o - seed).cwiseAbs().array() <= kCorridorBox.array()).all())
      near.emplace_back((o - seed).norm(), o);
  }
  std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [distance, o] : near) {
    if (static_cast<int>(corridor.faces.size()) >= kMaxFaces) break;
    // A point is dealt with once a face keeps the drone's centre a radius away from it.
    bool inside = true;
    for (const Halfspace& f : corridor.faces) inside = inside && f.normal.dot(o) < f.offset + kDroneRadius;
    if (!inside) continue;
    // Shrunk by the drone's radius; when the drone is closer than that, through the drone (it may
    // not come closer, and the seed stays inside).
    const Vec3 n = (o - seed) / distance;
    corridor.faces.push_back({n, n.dot(o) - std::min(kDroneRadius, distance)});
  }
  return corridor;
}

/// The pilot's straight reference path from the drone towards the joystick goal, cut where it
/// leaves the corridor (as the frontend's farthest visible No-Inflation cell would).
msgs::ReferencePath buildPath(const Vec3& from, const Vec3& direction, const Corridor& corridor, double speed,
                              TimeNs stamp) {
  const Vec3 goal = from + direction * speed * kLookAhead;
  double lo = 0.0, hi = 1.0;
  if (!corridor.contains(goal, 0.05)) {
    for (int k = 0; k < 40; ++k) {
      const double mid = 0.5 * (lo + hi);
      (corridor.contains(from + mid * (goal - from), 0.05) ? lo : hi) = mid;
    }
    hi = lo;
  }
  msgs::ReferencePath path;
  path.stamp = stamp;
  path.points = {from, from + hi * (goal - from)};
  path.no_inflation_begin = 0;
  path.goal = path.points.back();
  path.reference_speed = speed;
  path.yaw_reference = 0.0;
  return path;
}

/// The synthetic approach's recording, with what only it knows.
struct Approach {
  QpRecording qps;
  double min_obstacle_distance = std::numeric_limits<double>::infinity();
  int corridor_updates = 0;
};

/// One closed-loop flight; the QPs are recorded, and each tick's track() time.
Approach recordApproach(const control::ControllerConfig& config, const QpBenchOptions& options) {
  Rng rng(options.seed);
  Rng forest_rng = rng.fork(1);
  Rng gust_rng = rng.fork(2);
  const std::vector<Vec3> obstacles = makeForest(forest_rng, options);
  control::MpcController mpc(config);
  Approach rec;
  KinematicState state;
  state.position = Vec3(0.0, 0.0, kFlightHeight);
  Vec3 gust = Vec3::Zero();
  Corridor corridor;
  msgs::ReferencePath path;
  for (int tick = 0; tick < options.ticks; ++tick) {
    const double t = tick * kTickS;
    const TimeNs now = fromSeconds(t);
    if (tick % kPlanEveryTicks == 0) {
      // The pilot holds the stick forward and weaves left and right.
      const Vec3 direction = Vec3(1.0, 0.7 * std::sin(2.0 * kPi * t / 4.0), 0.0).normalized();
      corridor = buildCorridor(obstacles, state.position, now);
      path = buildPath(state.position, direction, corridor, options.pilot_speed_mps, now);
      ++rec.corridor_updates;
    }
    msgs::Odometry odom;
    odom.stamp = now;
    odom.position = state.position;
    odom.velocity = state.velocity;
    odom.acceleration = state.acceleration;
    odom.orientation = Quat::FromTwoVectors(Vec3::UnitZ(), state.acceleration + Vec3(0.0, 0.0, kGravity));
    Stopwatch watch;
    const Command& cmd = mpc.track(odom, path, corridor, now);
    rec.qps.add(mpc, cmd, watch.elapsedMs(), corridor.faces.size());

    // The vehicle flies the first step of the plan, pushed by a gust (an Ornstein-Uhlenbeck
    // acceleration of about 0.5 m/s^2).
    state = control::advance(state, cmd.jerks.front(), kTickS);
    for (int axis = 0; axis < 3; ++axis) gust[axis] = 0.97 * gust[axis] + 0.12 * gust_rng.normal();
    state.acceleration += gust * kTickS * 10.0;
    for (const Vec3& o : obstacles)
      rec.min_obstacle_distance = std::min(rec.min_obstacle_distance, (o - state.position).norm());
  }
  return rec;
}

}  // namespace

void QpRecording::add(const control::MpcController& controller, const Command& command, double track_ms,
                      std::size_t corridor_faces) {
  track_ms_.push_back(track_ms);
  if (command.fault != control::ControlFault::None) ++faults_[control::toString(command.fault)];
  faces_.push_back(static_cast<double>(corridor_faces));
  const control::MpcProblem& problem = controller.problem();
  if (constraint_matrices_.empty() || constraint_matrices_.back() != problem.constraintMatrix()) {
    constraint_matrices_.push_back(problem.constraintMatrix());
  }
  if (P_.size() == 0) P_ = problem.hessian();
  ticks_.push_back({constraint_matrices_.size() - 1, problem.gradient(), problem.lower(), problem.upper(),
                    problem.costConstant(command.predicted.front(), command.references)});
}

qp::DenseQp QpRecording::qpOf(const Tick& tick) const {
  return {P_, tick.q, constraint_matrices_[tick.matrix_version], tick.l, tick.u};
}

nlohmann::json benchQp(const control::ControllerConfig& config, const QpBenchOptions& options) {
  spdlog::info("bench qp: recording {} MPC ticks of an approach to a barrier", options.ticks);
  Approach rec = recordApproach(config, options);
  // The flight is deterministic: fly it again to take each tick's median track() time.
  std::vector<double>& track_ms = rec.qps.trackMs();
  std::vector<std::vector<double>> track_samples(track_ms.size());
  for (std::size_t k = 0; k < track_ms.size(); ++k) track_samples[k].push_back(track_ms[k]);
  for (int replay = 1; replay < options.replays; ++replay) {
    Approach again = recordApproach(config, options);
    for (std::size_t k = 0; k < track_ms.size(); ++k) track_samples[k].push_back(again.qps.trackMs()[k]);
  }
  for (std::size_t k = 0; k < track_ms.size(); ++k) track_ms[k] = median(track_samples[k]);
  nlohmann::json out = rec.qps.replay(config, options.replays, options.oracle_every);
  out["corridor_updates"] = rec.corridor_updates;
  out["min_obstacle_distance_m"] = rec.min_obstacle_distance;
  return out;
}

nlohmann::json QpRecording::replay(const control::ControllerConfig& config, int replays,
                                   int oracle_every) const {
  if (ticks_.empty()) throw std::runtime_error("bench plan: no QP was recorded");
  const auto n = P_.rows();
  const auto m = constraint_matrices_.front().rows();
  const std::size_t ticks = ticks_.size();

  // Our solver as the controller runs it: one persistent, warm-started instance.
  std::vector<std::vector<double>> warm_ms(ticks);
  std::vector<double> iterations, solved_flags, polished_flags, violations;
  std::vector<qp::Vector> solutions(ticks);
  std::vector<qp::SolveStatus> statuses(ticks);
  for (int replay = 0; replay < replays; ++replay) {
    qp::AdmmSolver solver(n, m, config.mpc.solver);
    solver.setMatrices(P_, constraint_matrices_.front());
    std::size_t version = 0;
    for (std::size_t k = 0; k < ticks; ++k) {
      const Tick& tick = ticks_[k];
      Stopwatch watch;
      if (tick.matrix_version != version) {
        version = tick.matrix_version;
        solver.setConstraintMatrix(constraint_matrices_[version]);
      }
      solver.setVectors(tick.q, tick.l, tick.u);
      const qp::SolveResult r = solver.solve();
      warm_ms[k].push_back(watch.elapsedMs());
      if (replay == 0) {
        iterations.push_back(r.iterations);
        solved_flags.push_back(r.status == qp::SolveStatus::Solved ? 1.0 : 0.0);
        polished_flags.push_back(r.polished ? 1.0 : 0.0);
        solutions[k] = solver.solution();
        statuses[k] = r.status;
        if (r.status == qp::SolveStatus::Solved)
          violations.push_back(qpOf(tick).constraintViolation(solver.solution()));
      }
    }
  }
  std::vector<double> qp_ms;
  for (auto& samples : warm_ms) qp_ms.push_back(median(samples));

  // The released code's way: a new solver every tick, cold.
  std::vector<double> rebuilt_ms, rebuilt_iterations;
  for (const Tick& tick : ticks_) {
    Stopwatch watch;
    qp::AdmmSolver fresh(n, m, config.mpc.solver);
    fresh.setMatrices(P_, constraint_matrices_[tick.matrix_version]);
    fresh.setVectors(tick.q, tick.l, tick.u);
    const qp::SolveResult r = fresh.solve();
    rebuilt_ms.push_back(watch.elapsedMs());
    rebuilt_iterations.push_back(r.iterations);
  }

  // The peer and oracle.
  std::vector<double> ipopt_ms;
  double max_rel_err = 0.0, max_abs_err = 0.0, oracle_violation = 0.0;
  int oracle_problems = 0, oracle_failures = 0;
  for (std::size_t k = 0; k < ticks; k += static_cast<std::size_t>(oracle_every)) {
    if (statuses[k] != qp::SolveStatus::Solved) continue;
    const qp::DenseQp problem = qpOf(ticks_[k]);
    Stopwatch watch;
    const qp::ReferenceSolution ref = qp::solveWithIpopt(problem);
    ipopt_ms.push_back(watch.elapsedMs());
    if (ref.outcome != qp::ReferenceSolution::Outcome::Solved) {
      ++oracle_failures;
      continue;
    }
    ++oracle_problems;
    const double ours = problem.objective(solutions[k]) + ticks_[k].cost_constant;
    const double theirs = ref.objective + ticks_[k].cost_constant;
    max_abs_err = std::max(max_abs_err, std::abs(ours - theirs));
    max_rel_err = std::max(max_rel_err, std::abs(ours - theirs) / std::max(std::abs(theirs), 1.0));
    oracle_violation = std::max(oracle_violation, problem.constraintViolation(solutions[k]));
  }

  nlohmann::json fallbacks = faults_;
  const double qp_median = median(qp_ms);
  const double ipopt_median = median(ipopt_ms);
  nlohmann::json out;
  out["ticks"] = ticks;
  out["variables"] = n;
  out["rows"] = m;
  out["qp_ms_median"] = qp_median;
  out["qp_ms_p99"] = quantile(qp_ms, 0.99);
  out["qp_ms_mean"] = mean(qp_ms);
  out["qp_iterations_median"] = median(iterations);
  out["qp_iterations_p99"] = quantile(iterations, 0.99);
  out["qp_iterations_max"] = *std::max_element(iterations.begin(), iterations.end());
  out["qp_solved_fraction"] = mean(solved_flags);
  out["qp_polished_fraction"] = mean(polished_flags);
  out["qp_max_violation"] =
      violations.empty() ? 0.0 : *std::max_element(violations.begin(), violations.end());
  out["qp_oracle_problems"] = oracle_problems;
  out["qp_oracle_failures"] = oracle_failures;
  out["qp_oracle_max_rel_obj_err"] = max_rel_err;
  out["qp_oracle_max_abs_obj_err"] = max_abs_err;
  out["qp_oracle_max_violation"] = oracle_violation;
  out["ipopt_ms_median"] = ipopt_median;
  out["qp_speedup_vs_ipopt"] = ipopt_median / qp_median;
  out["qp_ms_median_rebuilt"] = median(rebuilt_ms);
  out["qp_iterations_median_rebuilt"] = median(rebuilt_iterations);
  out["qp_iterations_p99_rebuilt"] = quantile(rebuilt_iterations, 0.99);
  out["warm_start_speedup"] = median(rebuilt_ms) / qp_median;
  out["mpc_track_ms_median"] = median(track_ms_);
  out["mpc_track_ms_p99"] = quantile(track_ms_, 0.99);
  out["corridor_faces_median"] = median(faces_);
  out["corridor_faces_max"] = *std::max_element(faces_.begin(), faces_.end());
  out["fallbacks"] = fallbacks;
  return out;
}

}  // namespace slopenav::bench
