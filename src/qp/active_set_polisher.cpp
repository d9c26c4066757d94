#include "slopenav/qp/active_set_polisher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "slopenav/common/rng.hpp"

namespace slopenav::qp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

ActiveSetPolisher::ActiveSetPolisher(Eigen::Index num_variables, Eigen::Index num_constraints,
                                     const PolishSettings& settings)
    : settings_(settings),
      n_(num_variables),
      rows_(static_cast<std::size_t>(num_constraints), 0),
      sides_(static_cast<std::size_t>(num_constraints), 0),
      A_active_(Matrix::Zero(num_constraints, num_variables)),
      schur_(Matrix::Zero(num_variables, num_variables)),
      llt_(num_variables),
      b_(Vector::Zero(num_constraints)),
      x_(Vector::Zero(num_variables)),
      y_active_(Vector::Zero(num_constraints)),
      y_(Vector::Zero(num_constraints)),
      ax_(Vector::Zero(num_constraints)),
      rx_(Vector::Zero(num_variables)),
      ry_(Vector::Zero(num_constraints)),
      dx_(Vector::Zero(num_variables)),
      px_(Vector::Zero(num_variables)),
      aty_(Vector::Zero(num_variables)) {}

void ActiveSetPolisher::beginSolve() {
  tried_ = 0;
  previous_guess_ = 0;
  first_guess_ = true;
  attempts_ = 0;
}

std::uint64_t ActiveSetPolisher::signature() const {
  std::uint64_t h = 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(count_);
  for (Eigen::Index a = 0; a < count_; ++a) {
    h = mix64(h ^ (static_cast<std::uint64_t>(rows_[static_cast<std::size_t>(a)]) * 4 +
                   static_cast<std::uint64_t>(sides_[static_cast<std::size_t>(a)] + 1)));
  }
  return h;
}

void ActiveSetPolisher::add(Eigen::Index row, signed char side) {
  rows_[static_cast<std::size_t>(count_)] = row;
  sides_[static_cast<std::size_t>(count_)] = side;
  ++count_;
}

bool ActiveSetPolisher::guess(const CompactProblem& p, const Vector& z, const Vector& y) {
  const Vector& l = *p.l;
  const Vector& u = *p.u;
  count_ = 0;
  for (Eigen::Index k = 0; k < p.rows; ++k) {
    if (k >= p.inequality_rows) {
      add(k, 0);
    } else if (y[k] < 0.0 && z[k] - l[k] < -y[k]) {
      add(k, -1);
    } else if (y[k] > 0.0 && u[k] - z[k] < y[k]) {
      add(k, 1);
    }
  }
  const std::uint64_t h = signature();
  const bool settled = first_guess_ || h == previous_guess_;
  previous_guess_ = h;
  first_guess_ = false;
  return settled && h != tried_;
}

bool ActiveSetPolisher::correct(const CompactProblem& p) {
  // Primal-dual active-set step from the last solution: a row is active on a side when its
  // multiplier (over rho) plus its excess over that bound points outwards.
  const Vector& l = *p.l;
  const Vector& u = *p.u;
  const std::uint64_t before = signature();
  count_ = 0;
  for (Eigen::Index k = 0; k < p.rows; ++k) {
    const double y_over_rho = y_[k] * (*p.rho_inv)[k];
    if (k >= p.inequality_rows) {
      add(k, 0);
    } else if (u[k] != kInf && y_over_rho + (ax_[k] - u[k]) > 0.0) {
      add(k, 1);
    } else if (l[k] != -kInf && y_over_rho + (ax_[k] - l[k]) < 0.0) {
      add(k, -1);
    }
  }
  return signature() != before;
}

bool ActiveSetPolisher::solveOnActiveSet(const CompactProblem& p) {
  // The equality-constrained QP on the active set, exactly:
  //   [P + delta I, A_a'; A_a, -delta I] [x; y_a] = [-q; b_a],
  // through its Schur complement (P + delta I + A_a' A_a / delta), with the effect of the
  // regularisation delta removed by iterative refinement against the unregularised system.
  const Matrix& P = *p.P;
  const Vector& q = *p.q;
  const Eigen::Index count = count_;
  for (Eigen::Index a = 0; a < count; ++a) {
    const Eigen::Index k = rows_[static_cast<std::size_t>(a)];
    b_[a] = sides_[static_cast<std::size_t>(a)] > 0 ? (*p.u)[k] : (*p.l)[k];
    A_active_.row(a) = p.A->row(k);
  }
  const double delta = settings_.regularization;
  const auto Aa = A_active_.topRows(count);
  for (Eigen::Index j = 0; j < n_; ++j) {
    for (Eigen::Index i = j; i < n_; ++i) schur_(i, j) = P(i, j) + Aa.col(i).dot(Aa.col(j)) / delta;
    schur_(j, j) += delta;
  }
  llt_.compute(schur_);
  if (llt_.info() != Eigen::Success) return false;
  x_.setZero();
  y_active_.head(count).setZero();
  for (int pass = 0; pass <= settings_.refinement_iterations; ++pass) {
    rx_ = -q;
    rx_.noalias() -= P * x_;
    rx_.noalias() -= Aa.transpose() * y_active_.head(count);
    ry_.head(count) = b_.head(count);
    ry_.head(count).noalias() -= Aa * x_;
    dx_ = rx_;
    dx_.noalias() += (1.0 / delta) * Aa.transpose() * ry_.head(count);
    llt_.solveInPlace(dx_);
    x_ += dx_;
    // dy = (A_a dx - r_y) / delta, accumulated into y_a.
    ry_.head(count).noalias() -= Aa * dx_;
    y_active_.head(count) -= ry_.head(count) / delta;
  }
  ax_.head(p.rows).noalias() = p.A->topRows(p.rows) * x_;
  y_.head(p.rows).setZero();
  for (Eigen::Index a = 0; a < count; ++a) y_[rows_[static_cast<std::size_t>(a)]] = y_active_[a];
  return true;
}

bool ActiveSetPolisher::kktHolds(const CompactProblem& p) {
  // Unscaled, to the tolerance: multipliers of the right sign, every bound (relative to the
  // bound), stationarity (relative to the dual scale).
  const double tol = settings_.tolerance;
  const Eigen::Index count = count_;
  // Nearly dependent active rows can break the solve down numerically; such a point is no answer.
  if (!x_.allFinite() || !y_active_.head(count).allFinite()) return false;
  const double y_scale = std::max(1.0, y_active_.head(count).cwiseAbs().maxCoeff());
  for (Eigen::Index a = 0; a < count; ++a) {
    const signed char side = sides_[static_cast<std::size_t>(a)];
    if ((side < 0 && y_active_[a] > tol * y_scale) || (side > 0 && y_active_[a] < -tol * y_scale))
      return false;
  }
  const Vector& l = *p.l;
  const Vector& u = *p.u;
  double primal = 0.0;
  for (Eigen::Index k = 0; k < p.rows; ++k) {
    const double unscale = (*p.row_unscale)[k];
    const double below = (l[k] - ax_[k]) * unscale, above = (ax_[k] - u[k]) * unscale;
    if (below > tol * std::max(1.0, std::abs(l[k] * unscale))) return false;
    if (above > tol * std::max(1.0, std::abs(u[k] * unscale))) return false;
    primal = std::max({primal, below, above});
  }
  px_.noalias() = *p.P * x_;
  aty_.noalias() = p.A->topRows(p.rows).transpose() * y_.head(p.rows);
  double dual = 0.0, dual_scale = 0.0;
  for (Eigen::Index j = 0; j < n_; ++j) {
    const double unscale = (*p.dual_unscale)[j];
    dual = std::max(dual, std::abs(px_[j] + (*p.q)[j] + aty_[j]) * unscale);
    dual_scale = std::max(
        {dual_scale, std::abs(px_[j]) * unscale, std::abs(aty_[j]) * unscale, std::abs((*p.q)[j]) * unscale});
  }
  if (dual > tol * std::max(1.0, dual_scale)) return false;
  primal_ = std::max(primal, 0.0);
  dual_ = dual;
  return true;
}

bool ActiveSetPolisher::polish(const CompactProblem& p) {
  tried_ = signature();
  ++attempts_;
  for (int round = 0;; ++round) {
    if (!solveOnActiveSet(p)) return false;
    if (kktHolds(p)) return true;
    if (round == settings_.active_set_rounds || !correct(p)) return false;
  }
}

}  // namespace slopenav::qp
