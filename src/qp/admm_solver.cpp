#include "slopenav/qp/admm_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace slopenav::qp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A row whose scaled bounds are closer than this is an equality (it gets the larger rho).
constexpr double kEqualityGap = 1e-4;
// Relative asymmetry of P that is still accepted as rounding.
constexpr double kSymmetryTolerance = 1e-9;
// Keeps the rho-update ratio finite when a residual or its scale is exactly zero.
constexpr double kRatioFloor = 1e-10;
// Below this an iterate difference is zero, and no certificate can be formed from it.
constexpr double kTinyNorm = 1e-30;

}  // namespace

const char* toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::Solved:
      return "solved";
    case SolveStatus::MaxIterations:
      return "max_iterations";
    case SolveStatus::PrimalInfeasible:
      return "primal_infeasible";
    case SolveStatus::DualInfeasible:
      return "dual_infeasible";
    case SolveStatus::NonConvex:
      return "non_convex";
    case SolveStatus::InvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

AdmmSolver::AdmmSolver(Eigen::Index num_variables, Eigen::Index num_constraints, const AdmmSettings& settings)
    : settings_(settings),
      n_(num_variables),
      m_(num_constraints),
      P_(Matrix::Zero(n_, n_)),
      A_(Matrix::Zero(m_, n_)),
      q_(Vector::Zero(n_)),
      l_(Vector::Constant(m_, -kInf)),
      u_(Vector::Constant(m_, kInf)),
      scaling_(n_, m_),
      P_s_(n_, n_),
      A_s_(m_, n_),
      q_s_(n_),
      l_s_(m_),
      u_s_(m_),
      kind_(static_cast<std::size_t>(m_), RowKind::Free),
      active_(static_cast<std::size_t>(m_), 0),
      A_c_(Matrix::Zero(m_, n_)),
      l_c_(m_),
      u_c_(m_),
      rho_c_(m_),
      rho_inv_c_(m_),
      e_inv_c_(m_),
      d_unscale_(n_),
      gram_ineq_(Matrix::Zero(n_, n_)),
      gram_eq_(Matrix::Zero(n_, n_)),
      kkt_(Matrix::Zero(n_, n_)),
      llt_(n_),
      rho_(settings.rho),
      x_(Vector::Zero(n_)),
      x_prev_(Vector::Zero(n_)),
      xt_(Vector::Zero(n_)),
      rhs_(Vector::Zero(n_)),
      z_(Vector::Zero(m_)),
      zt_(Vector::Zero(m_)),
      y_(Vector::Zero(m_)),
      y_prev_(Vector::Zero(m_)),
      w_(Vector::Zero(m_)),
      ax_(Vector::Zero(m_)),
      px_(Vector::Zero(n_)),
      aty_(Vector::Zero(n_)),
      delta_n_(Vector::Zero(n_)),
      delta_m_(Vector::Zero(m_)),
      x_out_(Vector::Zero(n_)),
      z_out_(Vector::Zero(m_)),
      y_out_(Vector::Zero(m_)),
      primal_certificate_(Vector::Zero(m_)),
      dual_certificate_(Vector::Zero(n_)),
      polisher_(n_, m_,
                PolishSettings{settings.polish_tolerance, settings.polish_regularization,
                               settings.polish_refinement_iterations, settings.polish_active_set_rounds}) {
  if (n_ < 1 || m_ < 0) throw std::invalid_argument("AdmmSolver: needs at least one variable and m >= 0");
  settings_.validate();
}

bool AdmmSolver::rejectMatrices(const char* why) {
  matrices_error_ = why;
  return false;
}

bool AdmmSolver::rejectVectors(const char* why) {
  vectors_error_ = why;
  return false;
}

bool AdmmSolver::setMatrices(const Matrix& P, const Matrix& A) {
  if (P.rows() != n_ || P.cols() != n_) return rejectMatrices("P has the wrong size");
  if (!P.allFinite()) return rejectMatrices("P has a non-finite entry");
  const double p_norm = P.cwiseAbs().maxCoeff();
  if ((P - P.transpose()).cwiseAbs().maxCoeff() > kSymmetryTolerance * std::max(1.0, p_norm)) {
    return rejectMatrices("P is not symmetric (give both triangles)");
  }
  if (!setConstraintMatrix(A)) return false;
  P_ = P;
  return true;
}

bool AdmmSolver::setConstraintMatrix(const Matrix& A) {
  if (A.rows() != m_ || A.cols() != n_) return rejectMatrices("A has the wrong size");
  if (!A.allFinite()) return rejectMatrices("A has a non-finite entry");
  A_ = A;
  matrices_dirty_ = true;
  matrices_error_ = "";
  return true;
}

bool AdmmSolver::setVectors(const Vector& q, const Vector& l, const Vector& u) {
  if (q.size() != n_) return rejectVectors("q has the wrong size");
  if (l.size() != m_ || u.size() != m_) return rejectVectors("l or u has the wrong size");
  if (!q.allFinite()) return rejectVectors("q has a non-finite entry");
  for (Eigen::Index i = 0; i < m_; ++i) {
    if (std::isnan(l[i]) || std::isnan(u[i])) return rejectVectors("l or u has a NaN entry");
    if (l[i] > u[i]) return rejectVectors("a lower bound exceeds its upper bound");
    if (isUpperInfinite(l[i]) || isLowerInfinite(u[i]))
      return rejectVectors("a bound is infinite on the wrong side");
  }
  q_ = q;
  l_ = l;
  u_ = u;
  vectors_dirty_ = true;
  vectors_error_ = "";
  return true;
}

const char* AdmmSolver::inputError() const {
  return *matrices_error_ != '\0' ? matrices_error_ : vectors_error_;
}

bool AdmmSolver::setProblem(const DenseQp& qp) {
  return setMatrices(qp.P, qp.A) && setVectors(qp.q, qp.l, qp.u);
}

bool AdmmSolver::warmStart(const Vector& x) {
  if (x.size() != n_ || !x.allFinite()) return false;
  x_out_ = x;
  z_out_.noalias() = A_ * x_out_;
  iterates_stale_ = true;
  return true;
}

bool AdmmSolver::warmStart(const Vector& x, const Vector& y) {
  if (y.size() != m_ || !y.allFinite() || !warmStart(x)) return false;
  y_out_ = y;
  return true;
}

void AdmmSolver::resetIterates() {
  x_out_.setZero();
  z_out_.setZero();
  y_out_.setZero();
  if (rho_ != settings_.rho) {
    rho_ = settings_.rho;
    factor_dirty_ = true;
  }
  iterates_stale_ = true;
}

void AdmmSolver::classifyRows() {
  for (Eigen::Index i = 0; i < m_; ++i) {
    RowKind kind = RowKind::Inequality;
    if (isLowerInfinite(l_[i]) && isUpperInfinite(u_[i])) {
      kind = RowKind::Free;
    } else if (u_s_[i] - l_s_[i] < kEqualityGap) {
      kind = RowKind::Equality;
    }
    if (kind != kind_[static_cast<std::size_t>(i)]) {
      kind_[static_cast<std::size_t>(i)] = kind;
      rows_dirty_ = true;
    }
  }
}

void AdmmSolver::compactRows() {
  m_act_ = 0;
  for (RowKind wanted : {RowKind::Inequality, RowKind::Equality}) {
    for (Eigen::Index i = 0; i < m_; ++i) {
      if (kind_[static_cast<std::size_t>(i)] == wanted) active_[static_cast<std::size_t>(m_act_++)] = i;
    }
    if (wanted == RowKind::Inequality) m_ineq_ = m_act_;
  }
  for (Eigen::Index j = 0; j < n_; ++j) {  // column by column: contiguous in both matrices
    for (Eigen::Index k = 0; k < m_act_; ++k) A_c_(k, j) = A_s_(active_[static_cast<std::size_t>(k)], j);
  }
  const Vector& e = scaling_.constraintScaling();
  for (Eigen::Index k = 0; k < m_act_; ++k) e_inv_c_[k] = 1.0 / e[active_[static_cast<std::size_t>(k)]];
  // Lower triangles of the Gram matrices; each entry is a dot product of two contiguous column
  // segments, which keeps this allocation-free and deterministic.
  const Eigen::Index m_eq = m_act_ - m_ineq_;
  for (Eigen::Index j = 0; j < n_; ++j) {
    for (Eigen::Index i = j; i < n_; ++i) {
      gram_ineq_(i, j) = A_c_.col(i).head(m_ineq_).dot(A_c_.col(j).head(m_ineq_));
      gram_eq_(i, j) = A_c_.col(i).segment(m_ineq_, m_eq).dot(A_c_.col(j).segment(m_ineq_, m_eq));
    }
  }
  setRhoVector();
}

void AdmmSolver::setRhoVector() {
  const double rho_eq = rho_ * settings_.equality_rho_factor;
  for (Eigen::Index k = 0; k < m_act_; ++k) {
    rho_c_[k] = k < m_ineq_ ? rho_ : rho_eq;
    rho_inv_c_[k] = 1.0 / rho_c_[k];
  }
}

bool AdmmSolver::factor() {
  const double rho_eq = rho_ * settings_.equality_rho_factor;
  for (Eigen::Index j = 0; j < n_; ++j) {
    for (Eigen::Index i = j; i < n_; ++i) {
      kkt_(i, j) = P_s_(i, j) + rho_ * gram_ineq_(i, j) + rho_eq * gram_eq_(i, j);
    }
    kkt_(j, j) += settings_.sigma;
  }
  llt_.compute(kkt_);
  ++factorizations_;
  factor_dirty_ = false;
  factor_ok_ = llt_.info() == Eigen::Success;
  return factor_ok_;
}

void AdmmSolver::prepare() {
  if (matrices_dirty_) {
    if (settings_.scaling_passes > 0) {
      scaling_.compute(P_, A_, q_, settings_.scaling_passes, P_s_, A_s_);
    } else {
      scaling_.setIdentity();
      P_s_ = P_;
      A_s_ = A_;
    }
    d_unscale_ = (scaling_.costScaling() * scaling_.variableScaling()).cwiseInverse();
    matrices_dirty_ = false;
    vectors_dirty_ = true;
    rows_dirty_ = true;
    iterates_stale_ = true;
  }
  const Vector& d = scaling_.variableScaling();
  const Vector& e = scaling_.constraintScaling();
  const double c = scaling_.costScaling();
  if (vectors_dirty_) {
    q_s_ = c * d.cwiseProduct(q_);
    for (Eigen::Index i = 0; i < m_; ++i) {
      l_s_[i] = isLowerInfinite(l_[i]) ? -kInf : e[i] * l_[i];
      u_s_[i] = isUpperInfinite(u_[i]) ? kInf : e[i] * u_[i];
    }
    classifyRows();
    vectors_dirty_ = false;
  }
  if (rows_dirty_) {
    compactRows();
    rows_dirty_ = false;
    factor_dirty_ = true;
    iterates_stale_ = true;
  }
  for (Eigen::Index k = 0; k < m_act_; ++k) {
    l_c_[k] = l_s_[active_[static_cast<std::size_t>(k)]];
    u_c_[k] = u_s_[active_[static_cast<std::size_t>(k)]];
  }
  if (iterates_stale_) {
    gatherIterates();
    iterates_stale_ = false;
  }
  if (factor_dirty_) factor();
}

void AdmmSolver::gatherIterates() {
  const Vector& d = scaling_.variableScaling();
  const Vector& e = scaling_.constraintScaling();
  const double c = scaling_.costScaling();
  x_ = x_out_.cwiseQuotient(d);
  for (Eigen::Index k = 0; k < m_act_; ++k) {
    const Eigen::Index r = active_[static_cast<std::size_t>(k)];
    z_[k] = e[r] * z_out_[r];
    y_[k] = c * y_out_[r] / e[r];
  }
}

void AdmmSolver::scatterIterates() {
  const Vector& d = scaling_.variableScaling();
  const Vector& e = scaling_.constraintScaling();
  const double c = scaling_.costScaling();
  x_out_ = x_.cwiseProduct(d);
  for (Eigen::Index i = 0; i < m_; ++i) {
    if (kind_[static_cast<std::size_t>(i)] == RowKind::Free) {
      z_out_[i] = A_.row(i).dot(x_out_);
      y_out_[i] = 0.0;
    }
  }
  for (Eigen::Index k = 0; k < m_act_; ++k) {
    const Eigen::Index r = active_[static_cast<std::size_t>(k)];
    z_out_[r] = z_[k] / e[r];
    y_out_[r] = y_[k] * e[r] / c;
  }
}

AdmmSolver::Residuals AdmmSolver::computeResiduals() {
  const auto A = A_c_.topRows(m_act_);
  ax_.head(m_act_).noalias() = A * x_;
  px_.noalias() = P_s_ * x_;
  aty_.noalias() = A.transpose() * y_.head(m_act_);
  Residuals r;
  r.primal_rows_converged = true;
  for (Eigen::Index k = 0; k < m_act_; ++k) {
    const double e_inv = e_inv_c_[k];
    const double res = std::abs(ax_[k] - z_[k]);
    const double row_scale = std::max(std::abs(ax_[k]), std::abs(z_[k])) * e_inv;
    r.primal = std::max(r.primal, res * e_inv);
    r.primal_scale = std::max(r.primal_scale, row_scale);
    // Row by row as well: a norm-wise relative test would judge a corridor row in metres against
    // the largest row of the problem (a jerk bound of 100 m/s^3, say).
    r.primal_rows_converged =
        r.primal_rows_converged && res * e_inv <= settings_.eps_abs + settings_.eps_rel * row_scale;
    r.primal_scaled = std::max(r.primal_scaled, res);
    r.primal_scale_scaled = std::max({r.primal_scale_scaled, std::abs(ax_[k]), std::abs(z_[k])});
  }
  for (Eigen::Index j = 0; j < n_; ++j) {
    const double d_inv = d_unscale_[j];
    const double res = std::abs(px_[j] + q_s_[j] + aty_[j]);
    r.dual = std::max(r.dual, res * d_inv);
    r.dual_scale = std::max(
        {r.dual_scale, std::abs(px_[j]) * d_inv, std::abs(aty_[j]) * d_inv, std::abs(q_s_[j]) * d_inv});
    r.dual_scaled = std::max(r.dual_scaled, res);
    r.dual_scale_scaled =
        std::max({r.dual_scale_scaled, std::abs(px_[j]), std::abs(aty_[j]), std::abs(q_s_[j])});
  }
  return r;
}

bool AdmmSolver::converged(const Residuals& r) const {
  return r.primal_rows_converged && r.dual <= settings_.eps_abs + settings_.eps_rel * r.dual_scale;
}

bool AdmmSolver::primalInfeasible() {
  // delta y of the last iteration converges to a certificate when the problem is infeasible.
  // Unscaled: y = E y_s / c (the factor c cancels in these tests), A'y = D^-1 A_s' y_s.
  const Vector& d = scaling_.variableScaling();
  double norm = 0.0;
  for (Eigen::Index k = 0; k < m_act_; ++k) {
    double dy = y_[k] - y_prev_[k];
    // A component pushing against an infinite bound cannot be part of a certificate.
    if (u_c_[k] == kInf) dy = std::min(dy, 0.0);
    if (l_c_[k] == -kInf) dy = std::max(dy, 0.0);
    delta_m_[k] = dy;
    norm = std::max(norm, std::abs(dy / e_inv_c_[k]));
  }
  if (norm < kTinyNorm) return false;
  const double eps = settings_.eps_primal_infeasible * norm;
  double support = 0.0;
  for (Eigen::Index k = 0; k < m_act_; ++k) {
    if (delta_m_[k] > 0.0) support += u_c_[k] * delta_m_[k];
    if (delta_m_[k] < 0.0) support += l_c_[k] * delta_m_[k];
  }
  if (!(support < -eps)) return false;
  delta_n_.noalias() = A_c_.topRows(m_act_).transpose() * delta_m_.head(m_act_);
  for (Eigen::Index j = 0; j < n_; ++j) {
    if (std::abs(delta_n_[j] / d[j]) > eps) return false;
  }
  primal_certificate_.setZero();
  for (Eigen::Index k = 0; k < m_act_; ++k) {
    primal_certificate_[active_[static_cast<std::size_t>(k)]] = delta_m_[k] / (e_inv_c_[k] * norm);
  }
  return true;
}

bool AdmmSolver::dualInfeasible() {
  // delta x of the last iteration converges to a direction of unbounded descent. Unscaled:
  // x = D x_s, P x = D^-1 P_s x_s / c, q'x = q_s'x_s / c, A x = E^-1 A_s x_s.
  const Vector& d = scaling_.variableScaling();
  const double c = scaling_.costScaling();
  delta_n_ = x_ - x_prev_;
  const double norm = delta_n_.cwiseProduct(d).cwiseAbs().maxCoeff();
  if (norm < kTinyNorm) return false;
  const double eps = settings_.eps_dual_infeasible * norm;
  if (!(q_s_.dot(delta_n_) / c < -eps)) return false;
  aty_.noalias() = P_s_ * delta_n_;
  for (Eigen::Index j = 0; j < n_; ++j) {
    if (std::abs(aty_[j] * d_unscale_[j]) > eps) return false;
  }
  delta_m_.head(m_act_).noalias() = A_c_.topRows(m_act_) * delta_n_;
  for (Eigen::Index k = 0; k < m_act_; ++k) {
    const double v = delta_m_[k] * e_inv_c_[k];
    const bool lower_bounded = l_c_[k] != -kInf;
    const bool upper_bounded = u_c_[k] != kInf;
    if (upper_bounded && v > eps) return false;
    if (lower_bounded && v < -eps) return false;
  }
  dual_certificate_ = delta_n_.cwiseProduct(d) / norm;
  return true;
}

void AdmmSolver::adaptRho(const Residuals& r) {
  const double primal = r.primal_scaled / (r.primal_scale_scaled + kRatioFloor);
  const double dual = r.dual_scaled / (r.dual_scale_scaled + kRatioFloor);
  const double proposed =
      std::clamp(rho_ * std::sqrt(primal / (dual + kRatioFloor)), settings_.rho_min, settings_.rho_max);
  if (proposed > rho_ * settings_.adaptive_rho_tolerance ||
      proposed < rho_ / settings_.adaptive_rho_tolerance) {
    rho_ = proposed;
    setRhoVector();
    factor();
  }
}

CompactProblem AdmmSolver::compactView() const {
  CompactProblem view;
  view.P = &P_s_;
  view.q = &q_s_;
  view.A = &A_c_;
  view.l = &l_c_;
  view.u = &u_c_;
  view.rho_inv = &rho_inv_c_;
  view.row_unscale = &e_inv_c_;
  view.dual_unscale = &d_unscale_;
  view.rows = m_act_;
  view.inequality_rows = m_ineq_;
  return view;
}

bool AdmmSolver::acceptPolish(const CompactProblem& view, Residuals& residuals) {
  if (!polisher_.polish(view)) return false;
  // The polished point becomes the iterate, so the next solve also starts from it.
  x_ = polisher_.x();
  for (Eigen::Index k = 0; k < m_act_; ++k) z_[k] = std::clamp(polisher_.Ax()[k], l_c_[k], u_c_[k]);
  y_.head(m_act_) = polisher_.y().head(m_act_);
  residuals.primal = polisher_.primalResidual();
  residuals.dual = polisher_.dualResidual();
  return true;
}

double AdmmSolver::objectiveOf(const Vector& x_unscaled) {
  px_.noalias() = P_ * x_unscaled;
  return 0.5 * x_unscaled.dot(px_) + q_.dot(x_unscaled);
}

SolveResult AdmmSolver::solve() {
  SolveResult result;
  factorizations_ = 0;
  polisher_.beginSolve();
  if (*inputError() != '\0') {
    result.status = SolveStatus::InvalidInput;
    return result;
  }
  prepare();
  result.status = SolveStatus::MaxIterations;
  const double sigma = settings_.sigma;
  const double alpha = settings_.alpha;
  const auto A = A_c_.topRows(m_act_);
  const CompactProblem view = compactView();
  Residuals residuals;
  int k = 0;
  while (factor_ok_ && k < settings_.max_iterations) {
    ++k;
    const bool check = k % settings_.check_interval == 0 || k == settings_.max_iterations;
    if (check) {
      x_prev_ = x_;
      y_prev_.head(m_act_) = y_.head(m_act_);
    }
    // x~ from the reduced KKT system, z~ = A x~.
    w_.head(m_act_) = rho_c_.head(m_act_).cwiseProduct(z_.head(m_act_)) - y_.head(m_act_);
    xt_ = sigma * x_ - q_s_;
    xt_.noalias() += A.transpose() * w_.head(m_act_);
    llt_.solveInPlace(xt_);
    zt_.head(m_act_).noalias() = A * xt_;
    // Relaxation, projection onto [l, u], dual ascent.
    x_ = alpha * xt_ + (1.0 - alpha) * x_;
    for (Eigen::Index i = 0; i < m_act_; ++i) {
      const double z_relaxed = alpha * zt_[i] + (1.0 - alpha) * z_[i];
      const double z_next = std::clamp(z_relaxed + y_[i] * rho_inv_c_[i], l_c_[i], u_c_[i]);
      y_[i] += rho_c_[i] * (z_relaxed - z_next);
      z_[i] = z_next;
    }
    if (!check) continue;
    residuals = computeResiduals();
    if (converged(residuals)) {
      result.status = SolveStatus::Solved;
      result.polished = settings_.polish && polisher_.guess(view, z_, y_) && acceptPolish(view, residuals);
      break;
    }
    if (primalInfeasible()) {
      result.status = SolveStatus::PrimalInfeasible;
      break;
    }
    if (dualInfeasible()) {
      result.status = SolveStatus::DualInfeasible;
      break;
    }
    if (settings_.polish && polisher_.guess(view, z_, y_) && acceptPolish(view, residuals)) {
      result.status = SolveStatus::Solved;
      result.polished = true;
      break;
    }
    if (settings_.adaptive_rho && k % settings_.adaptive_rho_interval == 0) adaptRho(residuals);
  }
  if (!factor_ok_) {
    // An indefinite P: the iterates are left as they were, and rho goes back to its start.
    result.status = SolveStatus::NonConvex;
    result.factorizations = factorizations_;
    rho_ = settings_.rho;
    factor_dirty_ = true;
    return result;
  }
  result.iterations = k;
  result.primal_residual = residuals.primal;
  result.dual_residual = residuals.dual;
  result.polish_attempts = polisher_.attempts();
  scatterIterates();
  result.objective = objectiveOf(x_out_);
  result.factorizations = factorizations_;
  result.rho = rho_;
  return result;
}

}  // namespace slopenav::qp
