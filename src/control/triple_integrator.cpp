#include "slopenav/control/triple_integrator.hpp"

#include <Eigen/Dense>

namespace slopenav::control {

void advanceAxis(double& p, double& v, double& a, double jerk, double duration) {
  const double t = duration, t2 = t * t, t3 = t2 * t;
  p += v * t + a * t2 / 2.0 + jerk * t3 / 6.0;
  v += a * t + jerk * t2 / 2.0;
  a += jerk * t;
}

KinematicState advance(const KinematicState& state, const Vec3& jerk, double duration) {
  KinematicState next = state;
  for (int axis = 0; axis < 3; ++axis) {
    advanceAxis(next.position[axis], next.velocity[axis], next.acceleration[axis], jerk[axis], duration);
  }
  return next;
}

CondensedModel::CondensedModel(int horizon_steps, double step)
    : horizon_(horizon_steps),
      step_(step),
      free_p_(horizon_steps, 3),
      free_v_(horizon_steps, 3),
      free_a_(horizon_steps, 3),
      forced_p_(Eigen::MatrixXd::Zero(horizon_steps, horizon_steps)),
      forced_v_(Eigen::MatrixXd::Zero(horizon_steps, horizon_steps)),
      forced_a_(Eigen::MatrixXd::Zero(horizon_steps, horizon_steps)) {
  // One step of eq. 12: s' = Ad s + Bd u.
  Eigen::Matrix3d Ad;
  Ad << 1.0, step, step * step / 2.0, 0.0, 1.0, step, 0.0, 0.0, 1.0;
  const Eigen::Vector3d Bd(step * step * step / 6.0, step * step / 2.0, step);
  // powers[k] = Ad^k; the response at step n to u_k is Ad^(n-1-k) Bd.
  Eigen::Matrix3d power = Eigen::Matrix3d::Identity();
  for (int n = 1; n <= horizon_steps; ++n) {
    const Eigen::Vector3d response = power * Bd;  // Ad^(n-1) Bd: effect of u_0 at step n
    power = Ad * power;                           // Ad^n
    free_p_.row(n - 1) = power.row(0);
    free_v_.row(n - 1) = power.row(1);
    free_a_.row(n - 1) = power.row(2);
    // The effect of u_k at step n depends only on n - k, so it fills a diagonal band.
    for (int k = 0; k + n <= horizon_steps; ++k) {
      forced_p_(k + n - 1, k) = response[0];
      forced_v_(k + n - 1, k) = response[1];
      forced_a_(k + n - 1, k) = response[2];
    }
  }
}

}  // namespace slopenav::control
