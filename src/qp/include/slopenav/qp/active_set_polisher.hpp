#pragma once
// The polish step of the ADMM solver: given the active set that ADMM's iterate points to, solve
// the equality-constrained QP on it exactly and accept the result only if it satisfies the KKT
// conditions of the whole problem. A rejected guess is corrected by a few primal-dual active-set
// steps (rows that the solution violates join, rows whose multiplier has the wrong sign leave).
//
// It works on the solver's scaled problem restricted to its constrained rows (the free rows are
// no part of it), and judges the KKT conditions in unscaled units.

#include <Eigen/Cholesky>
#include <cstdint>
#include <vector>

#include "slopenav/qp/dense_qp.hpp"

namespace slopenav::qp {

/// The solver's scaled problem over its constrained rows: inequality rows first, then equalities.
struct CompactProblem {
  const Matrix* P = nullptr;  ///< n x n, scaled
  const Vector* q = nullptr;  ///< n, scaled
  const Matrix* A = nullptr;  ///< rows used: the top `rows`
  const Vector* l = nullptr;  ///< scaled bounds of those rows
  const Vector* u = nullptr;
  const Vector* rho_inv = nullptr;       ///< 1 / rho of those rows
  const Vector* row_unscale = nullptr;   ///< multiplies a row value back to unscaled units (1/E)
  const Vector* dual_unscale = nullptr;  ///< multiplies a dual residual entry back (1/(c D))
  Eigen::Index rows = 0;
  Eigen::Index inequality_rows = 0;
};

struct PolishSettings {
  double tolerance = 1e-6;  ///< KKT tolerance (see AdmmSettings::polish_tolerance)
  double regularization = 1e-6;
  int refinement_iterations = 3;
  int active_set_rounds = 10;
};

class ActiveSetPolisher {
 public:
  ActiveSetPolisher(Eigen::Index num_variables, Eigen::Index num_constraints, const PolishSettings& settings);

  /// Forgets the active sets tried; call at the start of every solve.
  void beginSolve();
  /// Takes ADMM's active-set guess from the iterate (z, y): a row is active when its dual outweighs
  /// its distance to the bound (equalities always). True when it is worth polishing: not tried
  /// yet in this solve, and the same as at the previous call (or this is the first call, where a
  /// warm start's duals already point to the active set).
  bool guess(const CompactProblem& problem, const Vector& z, const Vector& y);
  /// Solves on the guessed set (corrected by up to active_set_rounds steps). True when the point
  /// meets the KKT conditions; it is then in x(), y(), Ax().
  bool polish(const CompactProblem& problem);

  int attempts() const { return attempts_; }
  const Vector& x() const { return x_; }             ///< scaled primal point (n)
  const Vector& y() const { return y_; }             ///< scaled duals of every compact row (0 when inactive)
  const Vector& Ax() const { return ax_; }           ///< A x of the compact rows (scaled)
  double primalResidual() const { return primal_; }  ///< unscaled bound violation
  double dualResidual() const { return dual_; }      ///< unscaled stationarity error

 private:
  std::uint64_t signature() const;
  void add(Eigen::Index row, signed char side);
  bool solveOnActiveSet(const CompactProblem& problem);
  bool kktHolds(const CompactProblem& problem);
  bool correct(const CompactProblem& problem);

  PolishSettings settings_;
  Eigen::Index n_;
  std::vector<Eigen::Index> rows_;  // compact row of each active row
  std::vector<signed char> sides_;  // -1 lower bound, +1 upper bound, 0 equality
  Eigen::Index count_ = 0;
  std::uint64_t tried_ = 0, previous_guess_ = 0;
  bool first_guess_ = true;
  int attempts_ = 0;
  Matrix A_active_, schur_;
  Eigen::LLT<Matrix> llt_;
  Vector b_, x_, y_active_, y_, ax_, rx_, ry_, dx_, px_, aty_;
  double primal_ = 0.0, dual_ = 0.0;
};

}  // namespace slopenav::qp
