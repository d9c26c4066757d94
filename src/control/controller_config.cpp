#include "slopenav/common/config.hpp"
#include "slopenav/control/mpc_controller.hpp"

namespace slopenav::control {

qp::AdmmSettings MpcConfig::defaultSolverSettings() {
  // The condensed MPC QP is poorly conditioned for ADMM alone, so the solve is ended by the
  // polish (exact on the active set ADMM points to, KKT-checked) as soon as it succeeds, which
  // in closed loop is at the first check. The ADMM tolerances are only the backstop; they are
  // tight because the relative test is dominated by the large jerk rows (100 m/s^3), which would
  // let corridor rows be violated by centimetres at OSQP's default 1e-3.
  qp::AdmmSettings s;
  s.eps_abs = 1e-5;
  s.eps_rel = 1e-5;
  s.check_interval = 5;
  s.adaptive_rho_interval = 25;
  s.max_iterations = 400;
  s.scaling_passes = 3;  // fewer passes than OSQP's 10 shorten the cold-start tail on this class
  s.polish = true;
  return s;
}

MpcConfig MpcConfig::fromYaml(const ConfigNode& mpc, const ConfigNode* solver) {
  MpcConfig c;
  mpc.read("horizon_steps", c.horizon_steps, 2, 100);
  mpc.read("step_s", c.step, Range{0.0, 1.0, true, false});
  if (const auto w = mpc.optionalChild("weights")) {
    w->read("position", c.weights.position, Range::nonNegative());
    w->read("jerk", c.weights.jerk, Range::nonNegative());
    w->read("jerk_change", c.weights.jerk_change, Range::nonNegative());
    w->read("terminal_velocity", c.weights.terminal_velocity, Range::nonNegative());
    w->read("terminal_acceleration", c.weights.terminal_acceleration, Range::nonNegative());
  }
  if (const auto l = mpc.optionalChild("limits")) {
    l->read("velocity", c.limits.velocity, Range::positive());
    l->read("acceleration_x", c.limits.acceleration_x, Range::positive());
    l->read("acceleration_y", c.limits.acceleration_y, Range::positive());
    l->read("acceleration_z_min", c.limits.acceleration_z_min, Range{-kGravity, 0.0, true, true});
    l->read("acceleration_z_max", c.limits.acceleration_z_max, Range{0.0, 5.0 * kGravity, true, false});
    l->read("jerk", c.limits.jerk, Range::positive());
  }
  mpc.read("corridor_face_capacity", c.corridor_face_capacity, 1, 1000);
  mpc.read("recovery_steps", c.recovery_steps, 1, 1000);
  mpc.read("recovery_margin_m", c.recovery_margin, Range::closed(0.0, 1.0));
  mpc.read("command_lookahead_s", c.command_lookahead, Range::closed(0.0, 1.0));
  if (c.command_lookahead > c.horizon_steps * c.step) {
    mpc.fail("command_lookahead_s", "must not exceed the horizon (horizon_steps * step_s)");
  }
  // A cost that ignores position would leave the QP without a unique solution.
  for (int axis = 0; axis < 3; ++axis) {
    if (c.weights.position[axis] <= 0.0 && c.weights.jerk[axis] <= 0.0) {
      mpc.fail("weights", "the position or the jerk weight must be positive on every axis");
    }
  }
  if (solver != nullptr) c.solver = qp::AdmmSettings::fromYaml(*solver);
  return c;
}

FallbackConfig FallbackConfig::fromYaml(const ConfigNode& node) {
  FallbackConfig c;
  node.read("odometry_timeout_s", c.odometry_timeout, Range{0.0, 10.0, true, false});
  node.read("plan_timeout_s", c.plan_timeout, Range{0.0, 10.0, true, false});
  node.read("level_gain", c.level_gain, Range{0.0, 100.0, true, false});
  return c;
}

ControllerConfig ControllerConfig::fromYaml(const ConfigNode& root) {
  ControllerConfig c;
  const auto solver = root.optionalChild("solver");
  if (const auto mpc = root.optionalChild("mpc")) {
    c.mpc = MpcConfig::fromYaml(*mpc, solver ? &*solver : nullptr);
  } else if (solver) {
    c.mpc.solver = qp::AdmmSettings::fromYaml(*solver);
  }
  if (const auto flatness = root.optionalChild("flatness")) c.flatness = FlatnessConfig::fromYaml(*flatness);
  if (const auto fallback = root.optionalChild("fallback")) c.fallback = FallbackConfig::fromYaml(*fallback);
  if (const auto brake = root.optionalChild("brake")) c.brake = BrakeLawConfig::fromYaml(*brake);
  return c;
}

ControllerConfig ControllerConfig::loadFile(const std::filesystem::path& file) {
  const ConfigNode root = ConfigNode::loadFile(file);
  ControllerConfig c = fromYaml(root);
  root.finish();
  return c;
}

}  // namespace slopenav::control
