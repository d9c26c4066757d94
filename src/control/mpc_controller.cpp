#include "slopenav/control/mpc_controller.hpp"

#include <algorithm>
#include <cmath>

#include "slopenav/control/braking_profile.hpp"

namespace slopenav::control {

const char* toString(ControlFault fault) {
  switch (fault) {
    case ControlFault::None:
      return "none";
    case ControlFault::CorridorFailure:
      return "corridor_failure";
    case ControlFault::QpInfeasible:
      return "qp_infeasible";
    case ControlFault::QpNotSolved:
      return "qp_not_solved";
    case ControlFault::StaleOdometry:
      return "stale_odometry";
    case ControlFault::StalePlan:
      return "stale_plan";
    case ControlFault::InvalidOdometry:
      return "invalid_odometry";
    case ControlFault::InvalidPath:
      return "invalid_path";
  }
  return "unknown";
}

const char* toString(CommandMode mode) {
  switch (mode) {
    case CommandMode::Tracking:
      return "tracking";
    case CommandMode::BrakeInCorridor:
      return "brake_in_corridor";
    case CommandMode::BrakeJerkLimited:
      return "brake_jerk_limited";
    case CommandMode::LevelHover:
      return "level_hover";
    case CommandMode::OnGround:
      return "on_ground";
  }
  return "unknown";
}

namespace {

// A relaxed box row gets this fraction of its limit on top of the braking stop's overshoot, so
// that the QP is not forced into exactly the maximal stop (a sliver of a feasible set, on which
// the solver's active set degenerates).
constexpr double kBoxRecoveryMargin = 0.01;

bool validOdometry(const msgs::Odometry& odom) {
  return odom.position.allFinite() && odom.velocity.allFinite() && odom.acceleration.allFinite() &&
         odom.orientation.coeffs().allFinite() && std::abs(odom.orientation.norm() - 1.0) < 1e-3;
}

bool validPath(const msgs::ReferencePath& path) {
  if (path.points.empty() || !std::isfinite(path.yaw_reference) || !std::isfinite(path.reference_speed) ||
      path.reference_speed < 0.0) {
    return false;
  }
  return std::all_of(path.points.begin(), path.points.end(), [](const Vec3& p) { return p.allFinite(); });
}

bool validCorridor(const msgs::Corridor& corridor) {
  if (corridor.faces.empty()) return false;
  return std::all_of(corridor.faces.begin(), corridor.faces.end(), [](const msgs::Halfspace& f) {
    return f.normal.allFinite() && std::isfinite(f.offset) && f.normal.norm() > 0.5;
  });
}

KinematicState stateOf(const msgs::Odometry& odom) {
  return {odom.position, odom.velocity, odom.acceleration};
}

bool sameFaces(const std::vector<msgs::Halfspace>& a, const std::vector<msgs::Halfspace>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].normal != b[i].normal || a[i].offset != b[i].offset) return false;
  }
  return true;
}

}  // namespace

MpcController::MpcController(const ControllerConfig& config)
    : config_(config), brake_law_(config_.brake, config_.mpc.limits) {
  config_.mpc.solver.validate();
  const int N = config_.mpc.horizon_steps;
  problem_ = std::make_unique<MpcProblem>(config_.mpc, config_.mpc.corridor_face_capacity);
  solver_ = std::make_unique<qp::AdmmSolver>(problem_->numVariables(), problem_->numConstraints(),
                                             config_.mpc.solver);
  solver_->setMatrices(problem_->hessian(), problem_->constraintMatrix());
  relaxation_.resize(N, problem_->faceCapacity());
  brake_states_.resize(static_cast<std::size_t>(N + 1));
  shifted_ = qp::Vector::Zero(problem_->numVariables());
  command_.predicted.resize(static_cast<std::size_t>(N + 1));
  command_.jerks.resize(static_cast<std::size_t>(N));
  command_.references.resize(static_cast<std::size_t>(N));
  last_valid_corridor_.faces.reserve(static_cast<std::size_t>(problem_->faceCapacity()));
}

MpcController::~MpcController() = default;

bool MpcController::isStale(TimeNs stamp, TimeNs now, double timeout) const {
  const double age = toSeconds(now - stamp);
  return age > timeout || age < -timeout;  // a stamp far in the future is a clock fault
}

void MpcController::beginCommand(TimeNs now) {
  command_.output = msgs::BodyRateThrust{};
  command_.output.stamp = now;
  command_.mode = CommandMode::LevelHover;
  command_.fault = ControlFault::None;
  command_.qp = qp::SolveResult{};
  command_.qp_solves = 0;
  command_.qp_iterations = 0;
  command_.corridor_relaxed = false;
  command_.corridor_violation = 0.0;
  command_.solver_rebuilt = false;
  command_.sampling = ReferenceSampling{};
  command_.acceleration_setpoint.setZero();
  command_.jerk_setpoint.setZero();
  command_.hold_point.setZero();
  command_.has_prediction = false;
}

const Command& MpcController::track(const msgs::Odometry& odom, const msgs::ReferencePath& path,
                                    const msgs::Corridor& corridor, TimeNs now) {
  if (!validOdometry(odom)) return levelHover(&odom.orientation, ControlFault::InvalidOdometry, now);
  if (isStale(odom.stamp, now, config_.fallback.odometry_timeout)) {
    return brakeFrom(odom, lastValidCorridor(), ControlFault::StaleOdometry, now, true, false);
  }
  if (!validPath(path))
    return brakeFrom(odom, lastValidCorridor(), ControlFault::InvalidPath, now, true, false);
  if (!validCorridor(corridor))
    return brakeFrom(odom, lastValidCorridor(), ControlFault::CorridorFailure, now, true, false);
  if (isStale(path.stamp, now, config_.fallback.plan_timeout) ||
      isStale(corridor.stamp, now, config_.fallback.plan_timeout)) {
    return brakeFrom(odom, lastValidCorridor(), ControlFault::StalePlan, now, true, false);
  }
  beginCommand(now);
  const KinematicState x0 = stateOf(odom);
  command_.sampling = sampleReferences(path.points, corridor, x0.position,
                                       path.reference_speed * config_.mpc.step, command_.references);
  if (!solveMpc(x0, corridor.faces, odom.stamp)) {
    const ControlFault fault = command_.qp.status == qp::SolveStatus::PrimalInfeasible
                                   ? ControlFault::QpInfeasible
                                   : ControlFault::QpNotSolved;
    // Braking in the same corridor would meet the same constraints; only an older one can help.
    const bool other_corridor = has_last_valid_ && !sameFaces(last_valid_corridor_.faces, corridor.faces);
    return brakeFrom(odom, lastValidCorridor(), fault, now, other_corridor, true);
  }
  if (&corridor != &last_valid_corridor_) {
    last_valid_corridor_.stamp = corridor.stamp;
    last_valid_corridor_.seed = corridor.seed;
    last_valid_corridor_.faces.assign(corridor.faces.begin(), corridor.faces.end());
  }
  has_last_valid_ = true;
  endBrakeEpisode();
  command_.mode = CommandMode::Tracking;
  commandFromSolution(x0, odom, path.yaw_reference, now);
  return command_;
}

const Command& MpcController::brake(const msgs::Odometry& odom, const msgs::Corridor* corridor, TimeNs now) {
  return brakeFrom(odom, corridor, ControlFault::None, now, true, false);
}

const Command& MpcController::brakeFrom(const msgs::Odometry& odom, const msgs::Corridor* corridor,
                                        ControlFault fault, TimeNs now, bool try_corridor,
                                        bool after_failed_solve) {
  if (!validOdometry(odom)) return levelHover(&odom.orientation, ControlFault::InvalidOdometry, now);
  // After a failed tracking solve of this tick the command already counts that solve.
  if (!after_failed_solve) beginCommand(now);
  command_.fault = fault;
  const KinematicState x0 = stateOf(odom);
  // The hold point: where the braking stops, re-predicted at every tick while the drone still moves
  // (so the vehicle's own lag is made up for), fixed once it is slower than hold_settle_speed.
  // Re-anchoring it at rest on every noisy estimate would let it wander and drift with the wind.
  if (!has_hold_point_ || isStale(last_brake_stamp_, now, config_.fallback.plan_timeout)) endBrakeEpisode();
  last_brake_stamp_ = now;
  const bool fix_hold = x0.velocity.norm() < config_.brake.hold_settle_speed;
  if (try_corridor && corridor != nullptr && validCorridor(*corridor)) {
    // Hold where a straight maximal stop ends; the corridor rows keep the plan inside.
    Vec3 hold = hold_point_;
    if (!hold_point_fixed_) {
      const BrakingProfile stop(x0, config_.mpc.limits);
      hold = stop.stateAt(stop.duration()).position;
    }
    std::fill(command_.references.begin(), command_.references.end(), hold);
    if (solveMpc(x0, corridor->faces, odom.stamp)) {
      hold_point_ = hold;
      has_hold_point_ = true;
      hold_point_fixed_ = hold_point_fixed_ || fix_hold;
      command_.hold_point = hold;
      command_.mode = CommandMode::BrakeInCorridor;
      commandFromSolution(x0, odom, yawOf(odom.orientation), now);
      return command_;
    }
  }
  return jerkLimitedBrake(x0, odom, fault, now, fix_hold);
}

void MpcController::ensureCapacity(std::size_t faces) {
  if (static_cast<int>(faces) <= problem_->faceCapacity()) return;
  // Rare: the corridor has more faces than rows were reserved for. Grow once, with head room.
  const int capacity = std::max(static_cast<int>(faces), problem_->faceCapacity() + 8);
  problem_ = std::make_unique<MpcProblem>(config_.mpc, capacity);
  solver_ = std::make_unique<qp::AdmmSolver>(problem_->numVariables(), problem_->numConstraints(),
                                             config_.mpc.solver);
  solver_->setMatrices(problem_->hessian(), problem_->constraintMatrix());
  relaxation_.resize(config_.mpc.horizon_steps, capacity);
  shifted_ = qp::Vector::Zero(problem_->numVariables());
  has_last_solve_ = false;
  command_.solver_rebuilt = true;
}

void MpcController::warmStartFor(TimeNs state_stamp) {
  // The horizon starts at the state's stamp. At 100 Hz it advances a tenth of a step per tick, so
  // the last solution (kept inside the solver) is the best start as it is; after a gap of whole
  // steps it is shifted by those steps, and after a gap longer than the horizon it is dropped.
  if (!has_last_solve_) return;
  const int N = config_.mpc.horizon_steps;
  const double elapsed = toSeconds(state_stamp - last_solve_stamp_);
  const int shift = static_cast<int>(std::floor(elapsed / config_.mpc.step + 0.5));
  if (shift == 0) return;
  if (shift < 0 || shift >= N) {
    solver_->resetIterates();
    return;
  }
  const qp::Vector& last = solver_->solution();
  for (int k = 0; k < N; ++k) shifted_.segment<3>(3 * k) = last.segment<3>(3 * std::min(k + shift, N - 1));
  solver_->warmStart(shifted_);
}

bool MpcController::violatesAtStart(const KinematicState& x0) const {
  const MpcLimits& lim = config_.mpc.limits;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(x0.velocity[axis]) > lim.velocity[axis]) return true;
    if (x0.acceleration[axis] > lim.accelerationMax(axis) ||
        x0.acceleration[axis] < lim.accelerationMin(axis)) {
      return true;
    }
  }
  for (const msgs::Halfspace& f : problem_->faces()) {
    if (f.signedDistance(x0.position) > 0.0) return true;
  }
  return false;
}

void MpcController::computeRelaxation(const KinematicState& x0) {
  // A stop that the QP's own model can fly: the closed-form maximal stop, discretised with
  // step-constant jerks (each the mean jerk of the exact profile over its step, so within the jerk
  // limit, and matching the profile's acceleration at every step), then, once the profile is at rest, a
  // two-step dead-beat that removes the small velocity the discretisation leaves. Relaxing every
  // row just enough to admit this stop keeps the QP feasible whatever the initial state.
  const int N = config_.mpc.horizon_steps;
  const double dt = config_.mpc.step;
  const MpcLimits& lim = config_.mpc.limits;
  const BrakingProfile profile(x0, lim);
  brake_states_[0] = x0;
  Vec3 dead_beat = Vec3::Zero();  // the second jerk of a running dead-beat
  bool dead_beat_pending = false;
  for (int k = 0; k < N; ++k) {
    const KinematicState& s = brake_states_[static_cast<std::size_t>(k)];
    Vec3 jerk;
    if ((k + 1) * dt <= profile.duration() + dt) {
      jerk = (profile.stateAt((k + 1) * dt).acceleration - s.acceleration) / dt;
    } else if (dead_beat_pending) {
      jerk = dead_beat;
      dead_beat_pending = false;
    } else {
      // Two steps to (v, a) = 0: j0 = -(v + 1.5 dt a) / dt^2, j1 = -a / dt - j0.
      jerk = -(s.velocity + 1.5 * dt * s.acceleration) / (dt * dt);
      dead_beat = -s.acceleration / dt - jerk;
      dead_beat_pending = true;
    }
    jerk = jerk.cwiseMax(-lim.jerk).cwiseMin(lim.jerk);
    brake_states_[static_cast<std::size_t>(k + 1)] = advance(s, jerk, dt);
  }
  relaxation_.clear();
  for (int n = 1; n <= N; ++n) {
    const KinematicState& s = brake_states_[static_cast<std::size_t>(n)];
    for (int axis = 0; axis < 3; ++axis) {
      const auto r = static_cast<std::size_t>(3 * (n - 1) + axis);
      const double over_v = std::abs(s.velocity[axis]) - lim.velocity[axis];
      const double over_a = std::max(s.acceleration[axis] - lim.accelerationMax(axis),
                                     lim.accelerationMin(axis) - s.acceleration[axis]);
      relaxation_.velocity[r] = over_v > 0.0 ? over_v + kBoxRecoveryMargin * lim.velocity[axis] : 0.0;
      relaxation_.acceleration[r] =
          over_a > 0.0 ? over_a + kBoxRecoveryMargin * lim.accelerationMax(axis) : 0.0;
    }
  }
  // Corridor rows: admit the brake's overshoot up to its peak, then shrink the allowance linearly
  // to zero over recovery_steps, which draws the drone back inside.
  const int F = problem_->faceCapacity();
  const int recovery = config_.mpc.recovery_steps;
  for (int i = 0; i < problem_->numFaces(); ++i) {
    const msgs::Halfspace& face = problem_->faces()[static_cast<std::size_t>(i)];
    double peak = 0.0;
    int peak_step = 0;
    for (int n = 1; n <= N; ++n) {
      const double over = face.signedDistance(brake_states_[static_cast<std::size_t>(n)].position);
      if (over > peak) {
        peak = over;
        peak_step = n;
      }
    }
    if (peak <= 0.0) continue;
    for (int n = 1; n <= N; ++n) {
      const double over =
          std::max(0.0, face.signedDistance(brake_states_[static_cast<std::size_t>(n)].position));
      const double allowance =
          n <= peak_step ? over : peak * std::max(0.0, 1.0 - static_cast<double>(n - peak_step) / recovery);
      relaxation_.corridor[static_cast<std::size_t>((n - 1) * F + i)] =
          allowance > 0.0 ? allowance + config_.mpc.recovery_margin : 0.0;
    }
  }
}

bool MpcController::solveMpc(const KinematicState& x0, const std::vector<msgs::Halfspace>& faces,
                             TimeNs state_stamp) {
  ensureCapacity(faces.size());
  if (!sameFaces(problem_->faces(), faces)) {
    problem_->setCorridor(faces);
    solver_->setConstraintMatrix(problem_->constraintMatrix());
  }
  warmStartFor(state_stamp);
  double violation = 0.0;
  for (const msgs::Halfspace& f : faces) violation = std::max(violation, f.signedDistance(x0.position));
  command_.corridor_violation = violation;

  // The hard problem first, unless x0 itself breaks a row; the relaxed one if that fails.
  bool relaxed = violatesAtStart(x0);
  if (relaxed) {
    computeRelaxation(x0);
  } else {
    relaxation_.clear();
  }
  for (int attempt = 0; attempt < 2; ++attempt) {
    problem_->setVectors(x0, command_.references, relaxation_);
    solver_->setVectors(problem_->gradient(), problem_->lower(), problem_->upper());
    command_.qp = solver_->solve();
    ++command_.qp_solves;
    command_.qp_iterations += command_.qp.iterations;
    if (command_.qp.status == qp::SolveStatus::Solved) break;
    if (relaxed) break;
    computeRelaxation(x0);
    relaxed = relaxation_.any();
    if (!relaxed) break;  // nothing to relax: the failure is not a feasibility problem
  }
  command_.corridor_relaxed = relaxed && relaxation_.any();
  const bool solved = command_.qp.status == qp::SolveStatus::Solved;
  if (solved) {
    last_solve_stamp_ = state_stamp;
    has_last_solve_ = true;
  } else {
    // Do not start the next tick from a failed iterate.
    solver_->resetIterates();
    has_last_solve_ = false;
  }
  return solved;
}

void MpcController::commandFromSolution(const KinematicState& x0, const msgs::Odometry& odom,
                                        double yaw_reference, TimeNs now) {
  const int N = config_.mpc.horizon_steps;
  const double dt = config_.mpc.step;
  const qp::Vector& jerks = solver_->solution();
  problem_->predict(x0, jerks, command_.predicted);
  for (int k = 0; k < N; ++k) command_.jerks[static_cast<std::size_t>(k)] = jerks.segment<3>(3 * k);
  command_.has_prediction = true;
  // The plan is read at the present (the odometry stamp plus its age) for the attitude, and
  // command_lookahead later for the thrust (see sendFlatOutputs), on the exact piecewise-cubic
  // prediction.
  const double horizon = N * dt;
  const double age = std::clamp(toSeconds(now - odom.stamp), 0.0, horizon);
  const auto step_at = [&](double t) {
    return static_cast<std::size_t>(std::min(static_cast<int>(t / dt), N - 1));
  };
  const auto plan_at = [&](double t) {
    const std::size_t k = step_at(t);
    return advance(command_.predicted[k], command_.jerks[k], t - static_cast<double>(k) * dt);
  };
  const double ahead = std::min(age + config_.mpc.command_lookahead, horizon);
  sendFlatOutputs(plan_at(age), command_.jerks[step_at(age)], plan_at(ahead).acceleration.z(), yaw_reference,
                  odom, now);
}

void MpcController::sendFlatOutputs(const KinematicState& present, const Vec3& jerk,
                                    double vertical_acceleration_ahead, double yaw_reference,
                                    const msgs::Odometry& odom, TimeNs now) {
  // What is sent follows how the vehicle realises it. Its horizontal acceleration is its attitude,
  // which integrates the body rates, so the rates come from the jerk and the acceleration planned
  // for the present: a look-ahead would skip the plan's first step and turn the thrust in a frame
  // the vehicle is not in yet (measured: a 2 m/s brake in a corridor then overshoots a face 0.6 m
  // ahead by 0.22 m instead of 6 mm). Its vertical acceleration is its thrust, which follows the
  // throttle within the motors' lag, so that part leads by command_lookahead.
  command_.acceleration_setpoint =
      Vec3(present.acceleration.x(), present.acceleration.y(), vertical_acceleration_ahead);
  command_.jerk_setpoint = jerk;
  command_.flatness = bodyRatesFromFlatOutputs(command_.acceleration_setpoint, jerk, yaw_reference,
                                               odom.orientation, config_.flatness, now);
  command_.output = command_.flatness.command;
}

const Command& MpcController::jerkLimitedBrake(const KinematicState& x0, const msgs::Odometry& odom,
                                               ControlFault fault, TimeNs now, bool fix_hold) {
  command_.mode = CommandMode::BrakeJerkLimited;
  command_.fault = fault;
  if (!hold_point_fixed_) hold_point_ = brake_law_.stopPoint(x0);
  has_hold_point_ = true;
  hold_point_fixed_ = hold_point_fixed_ || fix_hold;
  command_.hold_point = hold_point_;
  const int N = config_.mpc.horizon_steps;
  const double dt = config_.mpc.step;
  // The prediction is the law itself, integrated; jerks[k] is its mean jerk over step k (so the
  // accelerations match the prediction's at every step, and the jerk limit holds).
  command_.predicted[0] = x0;
  for (int n = 1; n <= N; ++n) {
    const KinematicState& before = command_.predicted[static_cast<std::size_t>(n - 1)];
    KinematicState& after = command_.predicted[static_cast<std::size_t>(n)];
    after = brake_law_.advance(before, &hold_point_, dt);
    command_.jerks[static_cast<std::size_t>(n - 1)] = (after.acceleration - before.acceleration) / dt;
  }
  command_.has_prediction = true;
  // Sent as in tracking: the law at the present (the estimate carried over its age) for the
  // attitude, command_lookahead later for the thrust. At the present the jerk is the law's own
  // feedback on the estimate, the one that keeps the brake quiet and stable.
  const double age = std::clamp(toSeconds(now - odom.stamp), 0.0, N * dt);
  const KinematicState present = brake_law_.advance(x0, &hold_point_, age);
  const KinematicState ahead = brake_law_.advance(present, &hold_point_, config_.mpc.command_lookahead);
  sendFlatOutputs(present, brake_law_.jerk(present, &hold_point_), ahead.acceleration.z(),
                  yawOf(odom.orientation), odom, now);
  return command_;
}

const Command& MpcController::idle(TimeNs now) {
  beginCommand(now);
  endBrakeEpisode();
  command_.mode = CommandMode::OnGround;
  command_.output.throttle = config_.flatness.throttle_min;
  return command_;
}

const Command& MpcController::hoverWithoutEstimate(TimeNs now) {
  return levelHover(nullptr, ControlFault::None, now);
}

const Command& MpcController::levelHover(const Quat* attitude, ControlFault fault, TimeNs now) {
  beginCommand(now);
  endBrakeEpisode();
  command_.mode = CommandMode::LevelHover;
  command_.fault = fault;
  command_.output.throttle = config_.flatness.hover_throttle;
  // Without a trustworthy state only the attitude can be acted on: turn the body z axis back to
  // vertical (rates in the body frame), or hold still when even the attitude is unusable.
  if (attitude && attitude->coeffs().allFinite() && attitude->norm() > 0.5) {
    const Quat unit = attitude->normalized();
    const Vec3 z_body = unit * Vec3::UnitZ();
    Vec3 rate = config_.fallback.level_gain * (unit.conjugate() * z_body.cross(Vec3::UnitZ()));
    rate.z() = 0.0;
    const double norm = rate.norm();
    if (norm > config_.flatness.max_roll_pitch_rate) rate *= config_.flatness.max_roll_pitch_rate / norm;
    command_.output.body_rate = rate;
  }
  return command_;
}

}  // namespace slopenav::control
