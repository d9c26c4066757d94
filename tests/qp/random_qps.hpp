#pragma once
// Randomised QPs for the solver tests: generic convex ones (feasible by construction), primal
// infeasible ones and unbounded (dual infeasible) ones.

#include <limits>

#include "slopenav/common/rng.hpp"
#include "slopenav/qp/dense_qp.hpp"

namespace slopenav::qp::testing {

inline Matrix randomMatrix(Rng& rng, Eigen::Index rows, Eigen::Index cols, double density = 1.0) {
  Matrix M = Matrix::Zero(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) {
      if (rng.uniform() < density) M(i, j) = rng.normal();
    }
  }
  return M;
}

inline Vector randomVector(Rng& rng, Eigen::Index size) {
  Vector v(size);
  for (Eigen::Index i = 0; i < size; ++i) v[i] = rng.normal();
  return v;
}

/// A convex QP with a known feasible point: rows are two-sided, one-sided or equalities around
/// A x_feasible. P may be rank deficient (rank `rank` of n), which keeps it PSD, not PD.
inline DenseQp randomFeasibleQp(Rng& rng, Eigen::Index n, Eigen::Index m, Eigen::Index rank, double density) {
  const double inf = std::numeric_limits<double>::infinity();
  DenseQp qp;
  const Matrix M = randomMatrix(rng, n, rank);
  qp.P = M * M.transpose();
  qp.P = 0.5 * (qp.P + qp.P.transpose()).eval();
  qp.q = randomVector(rng, n);
  qp.A = randomMatrix(rng, m, n, density);
  const Vector x_feasible = randomVector(rng, n);
  const Vector ax = qp.A * x_feasible;
  qp.l.resize(m);
  qp.u.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double kind = rng.uniform();
    const double lo = ax[i] - rng.uniform(0.0, 1.0), hi = ax[i] + rng.uniform(0.0, 1.0);
    if (kind < 0.1) {
      qp.l[i] = qp.u[i] = ax[i];
    } else if (kind < 0.3) {
      qp.l[i] = -inf;
      qp.u[i] = hi;
    } else if (kind < 0.5) {
      qp.l[i] = lo;
      qp.u[i] = inf;
    } else {
      qp.l[i] = lo;
      qp.u[i] = hi;
    }
  }
  // Box bounds on every variable keep the problem bounded even where P is singular.
  qp.A.conservativeResize(m + n, n);
  qp.A.bottomRows(n) = Matrix::Identity(n, n);
  qp.l.conservativeResize(m + n);
  qp.u.conservativeResize(m + n);
  qp.l.tail(n) = x_feasible.array() - 2.0;
  qp.u.tail(n) = x_feasible.array() + 2.0;
  return qp;
}

/// A feasible QP made infeasible by a pair of rows that ask a'x <= -1 and a'x >= 1.
inline DenseQp randomPrimalInfeasibleQp(Rng& rng, Eigen::Index n, Eigen::Index m) {
  DenseQp qp = randomFeasibleQp(rng, n, m, n, 1.0);
  const Eigen::Index rows = qp.A.rows();
  const Vector a = randomVector(rng, n);
  qp.A.conservativeResize(rows + 2, n);
  qp.A.row(rows) = a.transpose();
  qp.A.row(rows + 1) = 2.0 * a.transpose();
  qp.l.conservativeResize(rows + 2);
  qp.u.conservativeResize(rows + 2);
  qp.l[rows] = -std::numeric_limits<double>::infinity();
  qp.u[rows] = -1.0;
  qp.l[rows + 1] = 2.0;
  qp.u[rows + 1] = std::numeric_limits<double>::infinity();
  return qp;
}

/// An unbounded QP: P has a null direction d, q'd < 0 and every row is orthogonal to d.
inline DenseQp randomUnboundedQp(Rng& rng, Eigen::Index n, Eigen::Index m) {
  const double inf = std::numeric_limits<double>::infinity();
  const Vector d = randomVector(rng, n).normalized();
  const Matrix project = Matrix::Identity(n, n) - d * d.transpose();
  DenseQp qp;
  const Matrix M = project * randomMatrix(rng, n, n);
  qp.P = M * M.transpose();
  qp.P = 0.5 * (qp.P + qp.P.transpose()).eval();
  qp.q = project * randomVector(rng, n) - d;
  qp.A = randomMatrix(rng, m, n) * project;
  const Vector ax = qp.A * randomVector(rng, n);
  qp.l = ax.array() - 1.0;
  qp.u = ax.array() + 1.0;
  qp.u[0] = inf;
  return qp;
}

}  // namespace slopenav::qp::testing
