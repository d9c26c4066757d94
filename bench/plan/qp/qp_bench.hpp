#pragma once
// The backend part of `slopenav bench plan`: the MPC's QPs of a flight, recorded (from the
// closed-loop simulator, or from a synthetic approach: a drone pushed by the pilot through a small
// forest towards a barrier, the corridor rebuilt at 10 Hz, the MPC at 100 Hz with gusts), then
// replayed through
//   - our solver, persistent and warm-started (as the controller runs it),
//   - our solver rebuilt and cold-started every tick (what the released code does with OSQP),
//   - Ipopt (the independent peer and oracle), on every `oracle_every`-th QP.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "slopenav/control/mpc_controller.hpp"
#include "slopenav/qp/dense_qp.hpp"

namespace slopenav::bench {

/// The QPs the controller solved, one per recorded tick, with the controller's own time per tick.
class QpRecording {
 public:
  /// Records the QP the controller last built (call after a tick that solved one), and the
  /// tick's track() time.
  void add(const control::MpcController& controller, const control::Command& command, double track_ms,
           std::size_t corridor_faces);
  std::size_t size() const { return ticks_.size(); }
  std::vector<double>& trackMs() { return track_ms_; }

  /// Replays every QP through our persistent warm-started solver (`replays` times, each tick's
  /// median counts), a rebuilt cold solver, and Ipopt on every `oracle_every`-th QP. Fields:
  /// qp_ms_median, qp_ms_p99, qp_ms_mean, qp_iterations_median, qp_iterations_p99,
  /// qp_iterations_max, qp_solved_fraction, qp_polished_fraction, qp_oracle_max_rel_obj_err,
  /// qp_oracle_max_violation, qp_max_violation, ipopt_ms_median, qp_speedup_vs_ipopt,
  /// qp_ms_median_rebuilt, qp_iterations_median_rebuilt, qp_iterations_p99_rebuilt,
  /// warm_start_speedup, mpc_track_ms_median, mpc_track_ms_p99, corridor_faces_median,
  /// corridor_faces_max, fallbacks, ticks, variables, rows.
  nlohmann::json replay(const control::ControllerConfig& config, int replays, int oracle_every) const;

 private:
  struct Tick {
    std::size_t matrix_version = 0;
    qp::Vector q, l, u;
    double cost_constant = 0.0;
  };
  qp::DenseQp qpOf(const Tick& tick) const;

  qp::Matrix P_;
  std::vector<qp::Matrix> constraint_matrices_;
  std::vector<Tick> ticks_;
  std::vector<double> track_ms_;
  std::vector<double> faces_;
  std::map<std::string, int> faults_;  ///< the controller's own faults by name
};

struct QpBenchOptions {
  std::uint64_t seed = 1;
  int ticks = 800;                  ///< 100 Hz MPC ticks of the approach (8 s)
  int replays = 3;                  ///< each tick's time is the median over this many replays
  int oracle_every = 10;            ///< Ipopt solves every this many ticks' QP
  int trees = 60;                   ///< trunks scattered in front of the barrier
  int foliage_points = 3000;        ///< scattered foliage points, with a lane left free
  double barrier_distance_m = 9.0;  ///< the barrier (a wall of points) across the flight direction
  double pilot_speed_mps = 2.0;     ///< reference speed v_r
};

/// The synthetic approach, recorded and replayed: QpRecording::replay's fields, plus
/// corridor_updates and min_obstacle_distance_m.
nlohmann::json benchQp(const control::ControllerConfig& config, const QpBenchOptions& options);

}  // namespace slopenav::bench
