#pragma once
// The condensed QP of the MPC (the paper's eq. 11), with the 3N jerks as variables:
//   U = (u_0x, u_0y, u_0z, u_1x, ..., u_{N-1}z),
//   cost  sum_n ||p_ref,n - p_n||^2_Rp + ||u_{n-1}||^2_Ru + ||v_N||^2_RvN + ||a_N||^2_RaN
//         + sum_{n=0}^{N-2} ||u_{n+1} - u_n||^2_Rc             =  1/2 U'PU + q'U + const,
// so P is the Hessian of the cost (the jerk-change term contributes 2 R_c on the diagonal and
// -2 R_c between u_n and u_{n+1} of the same axis: the coupling is kept in full).
//
// Rows, in this fixed order (m = 9N + F N for a face capacity F):
//   [0, 3N)      v_n, n = 1..N, per axis          -v_max <= v_n <= v_max
//   [3N, 6N)     a_n, n = 1..N, per axis          a_min  <= a_n <= a_max
//   [6N, 9N)     u_k, k = 0..N-1, per axis        -j_max <= u_k <= j_max
//   [9N, 9N+FN)  face i at step n (row 9N + (n-1)F + i):   c_i . p_n <= d_i   (free if unused)

#include <vector>

#include "slopenav/control/mpc_config.hpp"
#include "slopenav/control/triple_integrator.hpp"
#include "slopenav/msgs/corridor.hpp"
#include "slopenav/qp/dense_qp.hpp"

namespace slopenav::control {

/// How far each row may be relaxed beyond its bound (metres for corridor rows, SI units of the row
/// for the box rows); all zero for the hard problem.
struct RowRelaxation {
  std::vector<double> velocity;      ///< 3N, indexed 3(n-1) + axis
  std::vector<double> acceleration;  ///< 3N
  std::vector<double> corridor;      ///< F N, indexed (n-1) F + i

  void resize(int horizon_steps, int face_capacity);
  void clear();
  bool any() const;
};

class MpcProblem {
 public:
  MpcProblem(const MpcConfig& config, int face_capacity);

  int horizonSteps() const { return n_steps_; }
  int faceCapacity() const { return capacity_; }
  int numVariables() const { return 3 * n_steps_; }
  int numConstraints() const { return (9 + capacity_) * n_steps_; }
  int corridorRow(int step, int face) const { return 9 * n_steps_ + (step - 1) * capacity_ + face; }

  /// Writes the corridor rows; returns false when there are more faces than the capacity.
  bool setCorridor(const std::vector<msgs::Halfspace>& faces);
  int numFaces() const { return num_faces_; }
  const std::vector<msgs::Halfspace>& faces() const { return faces_; }

  /// Writes q, l and u for the initial state x0, the N reference positions and the relaxation.
  void setVectors(const KinematicState& x0, const std::vector<Vec3>& references,
                  const RowRelaxation& relaxation);

  const qp::Matrix& hessian() const { return P_; }
  const qp::Matrix& constraintMatrix() const { return A_; }
  const qp::Vector& gradient() const { return q_; }
  const qp::Vector& lower() const { return l_; }
  const qp::Vector& upper() const { return u_; }
  /// The whole QP (a copy), for tests and benchmarks.
  qp::DenseQp qp() const { return {P_, q_, A_, l_, u_}; }

  /// The constant of the cost dropped from the QP for x0 and the references, so that
  /// 1/2 U'PU + q'U + costConstant() is the eq.-11 cost of U.
  double costConstant(const KinematicState& x0, const std::vector<Vec3>& references) const;

  /// States at steps 0..N (out[0] = x0) for the jerks U; `out` must have N + 1 entries.
  void predict(const KinematicState& x0, const qp::Vector& jerks, std::vector<KinematicState>& out) const;

  const CondensedModel& model() const { return model_; }
  const MpcConfig& config() const { return config_; }

 private:
  void buildHessian();
  void buildBoxRows();

  MpcConfig config_;
  int n_steps_;
  int capacity_;
  CondensedModel model_;
  qp::Matrix P_, A_;
  qp::Vector q_, l_, u_;
  std::vector<msgs::Halfspace> faces_;
  int num_faces_ = 0;
  // Free response of the initial state per axis (N x 3 each: column = axis).
  Eigen::MatrixXd free_p_, free_v_, free_a_;
};

}  // namespace slopenav::control
