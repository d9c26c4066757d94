#pragma once
// A dense convex quadratic program and the measures used to judge a solution of it.
//
//   minimise 1/2 x' P x + q' x   subject to   l <= A x <= u
//
// P is symmetric positive semi-definite and stored in full (both triangles). A bound at or beyond
// kInfinity in magnitude (or an IEEE infinity) means "no bound"; a row with both bounds infinite is
// a free row, which constrains nothing.

#include <Eigen/Core>
#include <algorithm>

namespace slopenav::qp {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

/// Bounds at or beyond this magnitude are infinite.
inline constexpr double kInfinity = 1e20;

inline bool isLowerInfinite(double l) { return l <= -kInfinity; }
inline bool isUpperInfinite(double u) { return u >= kInfinity; }

struct DenseQp {
  Matrix P;
  Vector q;
  Matrix A;
  Vector l;
  Vector u;

  Eigen::Index numVariables() const { return q.size(); }
  Eigen::Index numConstraints() const { return l.size(); }

  double objective(const Vector& x) const { return 0.5 * x.dot(P * x) + q.dot(x); }

  /// Largest violation of a bound by A x (0 when x is feasible).
  double constraintViolation(const Vector& x) const {
    const Vector ax = A * x;
    double worst = 0.0;
    for (Eigen::Index i = 0; i < ax.size(); ++i) {
      if (!isLowerInfinite(l[i])) worst = std::max(worst, l[i] - ax[i]);
      if (!isUpperInfinite(u[i])) worst = std::max(worst, ax[i] - u[i]);
    }
    return worst;
  }
};

}  // namespace slopenav::qp
