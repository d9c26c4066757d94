#pragma once
// Ruiz equilibration of a QP.
//
// The ADMM iteration converges much faster when the KKT matrix [P A'; A 0] has rows and columns
// of similar size. Ruiz's method divides every row and column by the square root of its
// infinity-norm, repeatedly, which drives all those norms towards 1. The result is
//   P_s = c D P D,  q_s = c D q,  A_s = E A D,  l_s = E l,  u_s = E u,
// with D (variables) and E (constraints) diagonal and c a cost scale, so that
//   x = D x_s,  y = E y_s / c.

#include "slopenav/qp/dense_qp.hpp"

namespace slopenav::qp {

class RuizScaling {
 public:
  RuizScaling(Eigen::Index num_variables, Eigen::Index num_constraints);

  /// Equilibrates (P, A) with `passes` passes and writes the scaled matrices. The cost scale
  /// normalises the mean column of P (q, which changes with every tick, is left out). Zero rows
  /// and columns keep scale 1.
  void compute(const Matrix& P, const Matrix& A, const Vector& q, int passes, Matrix& P_scaled,
               Matrix& A_scaled);

  /// Resets to the identity scaling.
  void setIdentity();

  const Vector& variableScaling() const { return d_; }    ///< D
  const Vector& constraintScaling() const { return e_; }  ///< E
  double costScaling() const { return c_; }               ///< c

 private:
  Vector d_, e_;
  double c_ = 1.0;
  Vector d_step_, e_step_, q_scaled_, q_work_, column_norms_, column_norms_a_;
};

}  // namespace slopenav::qp
