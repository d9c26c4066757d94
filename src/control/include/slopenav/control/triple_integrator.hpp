#pragma once
// The MPC's model of the vehicle (the paper's eq. 12): a triple integrator per world axis with
// jerk as input, x = (p, v, a), u = j, held constant over each step of length dt.

#include <Eigen/Core>

#include "slopenav/common/types.hpp"

namespace slopenav::control {

/// Position, velocity and acceleration in the world frame (ENU), SI units.
struct KinematicState {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
};

/// Exact motion under the constant jerk `jerk` for `duration` seconds (eq. 12 with dt = duration).
KinematicState advance(const KinematicState& state, const Vec3& jerk, double duration);

/// Scalar form of advance() for one axis: (p, v, a) in place.
void advanceAxis(double& p, double& v, double& a, double jerk, double duration);

/// The condensed (input-to-state) form of the model over a horizon of N steps, the same for every
/// axis: the state of an axis at step n = 1..N is
///   s_n = F.row(n-1) * (p0, v0, a0)  +  T.row(n-1) * (u_0, ..., u_{N-1})   (T lower triangular)
/// separately for position, velocity and acceleration.
class CondensedModel {
 public:
  CondensedModel(int horizon_steps, double step);

  int horizonSteps() const { return horizon_; }
  double step() const { return step_; }

  const Eigen::MatrixXd& positionFromState() const { return free_p_; }         ///< N x 3
  const Eigen::MatrixXd& velocityFromState() const { return free_v_; }         ///< N x 3
  const Eigen::MatrixXd& accelerationFromState() const { return free_a_; }     ///< N x 3
  const Eigen::MatrixXd& positionFromInputs() const { return forced_p_; }      ///< N x N
  const Eigen::MatrixXd& velocityFromInputs() const { return forced_v_; }      ///< N x N
  const Eigen::MatrixXd& accelerationFromInputs() const { return forced_a_; }  ///< N x N

 private:
  int horizon_;
  double step_;
  Eigen::MatrixXd free_p_, free_v_, free_a_;
  Eigen::MatrixXd forced_p_, forced_v_, forced_a_;
};

}  // namespace slopenav::control
