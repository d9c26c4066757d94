#pragma once
// The backend of the planner: the MPC (eq. 11-12) with its QP solver, the flatness map (eq. 13-14)
// and the fallbacks, behind the calls made at 100 Hz by the navigation stack:
//   track(): follow the frontend's reference path inside its corridor;
//   brake(): stop and hold — inside the last valid corridor when there is one, else by the
//            jerk-limited feedback brake (BrakeLaw) — after a failure the caller detected
//            (corridor failure, stale map, bad joystick input, ...). A run of brake ticks is one
//            episode with one hold point: where the braking stops, so that a long brake-and-hold
//            does not drift;
//   hoverWithoutEstimate(): hover throttle, zero rates, while there is no estimate at all.
// A brake or hover the caller asks for carries no fault of the controller's; the caller records
// its own reason.
// track() falls back to brake() by itself on stale or invalid odometry, path or corridor, and on
// a QP that cannot be solved. Every command says which mode produced it and why; none is ever
// computed without the acceleration and jerk limits, and none ignores a valid corridor.
//
// Nothing is allocated per tick (the returned Command lives in the controller and is reused),
// except when a corridor has more faces than the configured capacity: the QP then grows once.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "slopenav/control/brake_law.hpp"
#include "slopenav/control/flatness.hpp"
#include "slopenav/control/mpc_config.hpp"
#include "slopenav/control/mpc_problem.hpp"
#include "slopenav/control/reference_sampler.hpp"
#include "slopenav/control/triple_integrator.hpp"
#include "slopenav/msgs/body_rate_thrust.hpp"
#include "slopenav/msgs/corridor.hpp"
#include "slopenav/msgs/odometry.hpp"
#include "slopenav/msgs/reference_path.hpp"
#include "slopenav/qp/admm_solver.hpp"

namespace slopenav::control {

/// What the controller itself found wrong with its inputs or its QP, when a command is not plain
/// tracking for a reason of its own. A brake the caller asked for carries None: the caller knows
/// why it asked (the navigation stack counts both, see nav/fallback_cause.hpp).
enum class ControlFault : std::uint8_t {
  None,             ///< nothing wrong here (tracking, or a brake the caller asked for)
  CorridorFailure,  ///< no corridor, an empty one, or one with non-finite faces
  QpInfeasible,     ///< the QP is infeasible even with the recovery relaxation
  QpNotSolved,      ///< the solver stopped without a solution (iteration limit, numerical trouble)
  StaleOdometry,    ///< odometry older than fallback.odometry_timeout
  StalePlan,        ///< reference path or corridor older than fallback.plan_timeout
  InvalidOdometry,  ///< non-finite odometry: no state to brake from
  InvalidPath,      ///< empty path, non-finite point, speed or yaw reference
};
const char* toString(ControlFault fault);

enum class CommandMode : std::uint8_t {
  Tracking,          ///< the MPC following the reference path
  BrakeInCorridor,   ///< the MPC stopping at the braking point inside a corridor
  BrakeJerkLimited,  ///< the jerk-limited feedback brake, BrakeLaw (no usable corridor or QP)
  LevelHover,        ///< no usable state estimate: level the attitude, hover throttle
  OnGround,          ///< standing on the ground: motors at idle, no rates
};
const char* toString(CommandMode mode);

struct FallbackConfig {
  double odometry_timeout = 0.05;  ///< s; odometry comes at 200 Hz
  double plan_timeout = 0.3;       ///< s; path and corridor come at 10 Hz
  double level_gain = 4.0;         ///< 1/s, attitude levelling rate in LevelHover
  static FallbackConfig fromYaml(const ConfigNode& node);
};

struct ControllerConfig {
  MpcConfig mpc;
  FlatnessConfig flatness;
  FallbackConfig fallback;
  BrakeLawConfig brake;
  /// Reads the `mpc`, `solver`, `flatness`, `fallback` and `brake` mappings (the caller calls
  /// finish()).
  static ControllerConfig fromYaml(const ConfigNode& root);
  /// Loads and checks a whole file (config/control.yaml), unknown keys included.
  static ControllerConfig loadFile(const std::filesystem::path& file);
};

struct Command {
  msgs::BodyRateThrust output;  ///< what goes to the autopilot
  CommandMode mode = CommandMode::LevelHover;
  ControlFault fault = ControlFault::None;
  qp::SolveResult qp;               ///< the last QP solve behind this command (iterations = 0 if none)
  int qp_solves = 0;                ///< QP solves this tick (a relaxed retry or a brake adds one)
  int qp_iterations = 0;            ///< ADMM iterations over those solves
  bool corridor_relaxed = false;    ///< rows were relaxed to keep the QP feasible (recovery)
  double corridor_violation = 0.0;  ///< how far x0 is outside the corridor, m (0 inside)
  bool solver_rebuilt = false;      ///< the QP grew for a corridor with more faces than the capacity
  ReferenceSampling sampling;
  /// a sent through the flatness map: horizontally the plan's at the present, vertically the
  /// plan's command_lookahead later (the thrust leads; the attitude integrates the rates).
  Vec3 acceleration_setpoint = Vec3::Zero();
  Vec3 jerk_setpoint = Vec3::Zero();  ///< j sent through the flatness map: the plan's at the present
  FlatnessCommand flatness;
  /// The brake episode's hold point (brake modes only): where the braking stops.
  Vec3 hold_point = Vec3::Zero();
  bool has_prediction = false;
  std::vector<KinematicState> predicted;  ///< steps 0..N (x0 first), world frame
  std::vector<Vec3> jerks;                ///< u_0..u_{N-1}
  std::vector<Vec3> references;           ///< p_ref,1..N (tracking only)
};

class MpcController {
 public:
  explicit MpcController(const ControllerConfig& config);
  ~MpcController();
  MpcController(const MpcController&) = delete;
  MpcController& operator=(const MpcController&) = delete;

  /// Follows `path` inside `corridor` from the state in `odom`. Valid until the next call.
  const Command& track(const msgs::Odometry& odom, const msgs::ReferencePath& path,
                       const msgs::Corridor& corridor, TimeNs now);
  /// Brakes to a hover: inside `corridor` (usually lastValidCorridor(); may be null) if the QP can
  /// be solved there, else with the jerk-limited brake law.
  const Command& brake(const msgs::Odometry& odom, const msgs::Corridor* corridor, TimeNs now);
  /// There is no state estimate at all (the estimator is still initialising): hover throttle and
  /// zero body rates, the autopilot's rate loop holding the attitude.
  const Command& hoverWithoutEstimate(TimeNs now);
  /// Standing on the ground: idle throttle (throttle_min), zero body rates.
  const Command& idle(TimeNs now);

  /// The last corridor a tracking solve succeeded in, or null.
  const msgs::Corridor* lastValidCorridor() const {
    return has_last_valid_ ? &last_valid_corridor_ : nullptr;
  }
  const ControllerConfig& config() const { return config_; }
  /// The QP as last solved (for tests and benchmarks).
  const MpcProblem& problem() const { return *problem_; }
  const qp::AdmmSolver& solver() const { return *solver_; }

 private:
  void beginCommand(TimeNs now);
  bool solveMpc(const KinematicState& x0, const std::vector<msgs::Halfspace>& faces, TimeNs state_stamp);
  void ensureCapacity(std::size_t faces);
  void warmStartFor(TimeNs state_stamp);
  bool violatesAtStart(const KinematicState& x0) const;
  void computeRelaxation(const KinematicState& x0);
  const Command& brakeFrom(const msgs::Odometry& odom, const msgs::Corridor* corridor, ControlFault fault,
                           TimeNs now, bool try_corridor, bool after_failed_solve);
  const Command& jerkLimitedBrake(const KinematicState& x0, const msgs::Odometry& odom, ControlFault fault,
                                  TimeNs now, bool fix_hold);
  void endBrakeEpisode() {
    has_hold_point_ = false;
    hold_point_fixed_ = false;
  }
  /// Hover throttle, levelling `attitude` when it is usable (null: none known, zero rates).
  const Command& levelHover(const Quat* attitude, ControlFault fault, TimeNs now);
  void commandFromSolution(const KinematicState& x0, const msgs::Odometry& odom, double yaw_reference,
                           TimeNs now);
  void sendFlatOutputs(const KinematicState& present, const Vec3& jerk, double vertical_acceleration_ahead,
                       double yaw_reference, const msgs::Odometry& odom, TimeNs now);
  bool isStale(TimeNs stamp, TimeNs now, double timeout) const;

  ControllerConfig config_;
  std::unique_ptr<MpcProblem> problem_;
  std::unique_ptr<qp::AdmmSolver> solver_;
  Command command_;
  RowRelaxation relaxation_;
  std::vector<KinematicState> brake_states_;
  qp::Vector shifted_;
  TimeNs last_solve_stamp_ = 0;
  bool has_last_solve_ = false;
  msgs::Corridor last_valid_corridor_;
  bool has_last_valid_ = false;
  BrakeLaw brake_law_;
  // The running brake episode: its hold point follows the predicted stop while the drone is faster
  // than the hold's own speed cap, and is fixed from then on.
  Vec3 hold_point_ = Vec3::Zero();
  bool has_hold_point_ = false;
  bool hold_point_fixed_ = false;
  TimeNs last_brake_stamp_ = 0;
};

}  // namespace slopenav::control
