#include "slopenav/qp/ruiz_scaling.hpp"

#include <algorithm>
#include <cmath>

namespace slopenav::qp {

namespace {

// Norms below kMinNorm belong to (numerically) empty rows or columns, which keep scale 1; scale
// factors are bounded so that a badly posed problem cannot overflow.
constexpr double kMinNorm = 1e-4;
constexpr double kMaxNorm = 1e4;

double boundedNorm(double norm) { return norm < kMinNorm ? 1.0 : std::min(norm, kMaxNorm); }

}  // namespace

RuizScaling::RuizScaling(Eigen::Index num_variables, Eigen::Index num_constraints)
    : d_(Vector::Ones(num_variables)),
      e_(Vector::Ones(num_constraints)),
      d_step_(num_variables),
      e_step_(num_constraints),
      q_scaled_(num_variables),
      q_work_(num_constraints),
      column_norms_(num_variables),
      column_norms_a_(num_variables) {}

void RuizScaling::setIdentity() {
  d_.setOnes();
  e_.setOnes();
  c_ = 1.0;
}

void RuizScaling::compute(const Matrix& P, const Matrix& A, const Vector& q, int passes, Matrix& P_scaled,
                          Matrix& A_scaled) {
  const Eigen::Index n = P.cols();
  const Eigen::Index m = A.rows();
  P_scaled = P;
  A_scaled = A;
  q_scaled_ = q;
  setIdentity();
  // Column norms of the KKT matrix [P A'; A 0]: max(||P_j||, ||A_j||) for a variable, ||A_i'|| for
  // a constraint. Each pass reads them off the matrices as the previous pass scales them.
  d_step_.setZero();
  e_step_.setZero();
  for (Eigen::Index j = 0; j < n; ++j) {
    d_step_[j] = P_scaled.col(j).cwiseAbs().maxCoeff();
    if (m > 0) {
      d_step_[j] = std::max(d_step_[j], A_scaled.col(j).cwiseAbs().maxCoeff());
      e_step_ = e_step_.cwiseMax(A_scaled.col(j).cwiseAbs());
    }
  }
  for (int pass = 0; pass < passes; ++pass) {
    for (Eigen::Index j = 0; j < n; ++j) d_step_[j] = 1.0 / std::sqrt(boundedNorm(d_step_[j]));
    for (Eigen::Index i = 0; i < m; ++i) e_step_[i] = 1.0 / std::sqrt(boundedNorm(e_step_[i]));
    d_ = d_.cwiseProduct(d_step_);
    e_ = e_.cwiseProduct(e_step_);
    q_scaled_ = q_scaled_.cwiseProduct(d_step_);
    // Scale, and measure for the next pass (the cost scale is applied below, uniformly).
    double mean_column = 0.0;
    Vector& next_rows = q_work_;
    next_rows.setZero();
    for (Eigen::Index j = 0; j < n; ++j) {
      P_scaled.col(j) = P_scaled.col(j).cwiseProduct(d_step_) * d_step_[j];
      column_norms_[j] = P_scaled.col(j).cwiseAbs().maxCoeff();
      mean_column += column_norms_[j];
      if (m > 0) {
        A_scaled.col(j) = A_scaled.col(j).cwiseProduct(e_step_) * d_step_[j];
        column_norms_a_[j] = A_scaled.col(j).cwiseAbs().maxCoeff();
        next_rows = next_rows.cwiseMax(A_scaled.col(j).cwiseAbs());
      } else {
        column_norms_a_[j] = 0.0;
      }
    }
    // Cost scale: bring the average column of P to 1. (The linear term is left out on purpose:
    // it changes every tick with the state, and a scale that followed it would move the
    // factorisation's balance between P and rho A'A away from where rho was adapted.)
    const double gamma = 1.0 / boundedNorm(mean_column / static_cast<double>(n));
    P_scaled *= gamma;
    q_scaled_ *= gamma;
    c_ *= gamma;
    for (Eigen::Index j = 0; j < n; ++j) d_step_[j] = std::max(gamma * column_norms_[j], column_norms_a_[j]);
    if (m > 0) e_step_ = next_rows;
  }
}

}  // namespace slopenav::qp
