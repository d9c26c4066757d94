#pragma once
// A dense ADMM solver for convex QPs of model-predictive-control size (the OSQP method).
//
//   minimise 1/2 x' P x + q' x   subject to   l <= A x <= u        (see dense_qp.hpp)
//
// Made for a controller that solves a slightly different problem every tick:
// - a persistent workspace: every buffer is allocated in the constructor, and solve() allocates
//   nothing;
// - a persistent factorisation of P + sigma I + A' diag(rho) A, refactored only when the matrices,
//   the rows' kinds or rho change (rho changes at a fixed iteration interval, so results are
//   deterministic: the same calls give bitwise the same results);
// - warm start: x, z, y and rho are kept between solves (also across a change of the matrices,
//   through the unscaled values);
// - a fixed row count: rows with both bounds infinite (e.g. unused corridor planes) are free and
//   are left out of the iteration altogether, so padding costs nothing and changes nothing;
// - Ruiz scaling, per-row rho (equality rows get a larger one), primal and dual infeasibility
//   detection with certificates;
// - an active-set polish that, once ADMM points to the right active set, ends the solve with an
//   exact, KKT-checked solution (docs/qp.md explains why the MPC's QPs need it);
// - non-finite or inconsistent input is rejected with a status, never turned into NaN output.

#include <Eigen/Cholesky>
#include <optional>
#include <vector>

#include "slopenav/qp/active_set_polisher.hpp"
#include "slopenav/qp/dense_qp.hpp"
#include "slopenav/qp/ruiz_scaling.hpp"

namespace slopenav {
class ConfigNode;
}

namespace slopenav::qp {

struct AdmmSettings {
  double rho = 0.1;       ///< initial ADMM step size (of the scaled problem)
  double rho_min = 1e-6;  ///< adaptive rho stays in [rho_min, rho_max]
  double rho_max = 1e6;
  double equality_rho_factor = 1e3;  ///< rho of equality rows = factor * rho
  double sigma = 1e-6;               ///< proximal weight on x, keeps the system positive definite
  double alpha = 1.6;                ///< over-relaxation, in (0, 2)
  /// Tolerances of the ADMM termination test: each row's |A x - z| <= eps_abs + eps_rel *
  /// max(|A x|, |z|) of that row, and ||P x + q + A'y|| <= eps_abs + eps_rel * max(||P x||,
  /// ||A'y||, ||q||) (infinity norms, unscaled).
  double eps_abs = 1e-3;
  double eps_rel = 1e-3;
  double eps_primal_infeasible = 1e-4;
  double eps_dual_infeasible = 1e-4;
  int max_iterations = 4000;
  int check_interval = 25;  ///< termination and infeasibility are checked every k iterations
  bool adaptive_rho = true;
  int adaptive_rho_interval = 25;     ///< iterations between rho updates; a multiple of check_interval
  double adaptive_rho_tolerance = 5;  ///< a new rho is adopted only when it differs by this factor
  int scaling_passes = 10;            ///< Ruiz passes; 0 disables scaling
  /// Active-set polish: solve the equality-constrained QP on the active set that ADMM points to,
  /// and accept the result when it meets the KKT conditions to polish_tolerance (bound violation
  /// relative to each bound, stationarity relative to the dual scale, multiplier signs). It is
  /// tried at the first check (a warm start's duals already point to the active set) and then
  /// whenever ADMM's guess is new and was the same at the previous check; rejected guesses are
  /// corrected by a few primal-dual active-set steps. An accepted polish ends the solve: ADMM
  /// only has to find the active set, not converge.
  bool polish = false;
  double polish_tolerance = 1e-6;
  double polish_regularization = 1e-6;  ///< delta of the regularised KKT system (scaled problem)
  int polish_refinement_iterations = 3;
  /// Primal-dual active-set corrections of a rejected polish before giving up (0: OSQP's polish).
  int polish_active_set_rounds = 10;

  /// Reads the keys of a `solver` mapping and validates them (ranges and the rules below).
  static AdmmSettings fromYaml(const ConfigNode& node);

  struct Problem {
    const char* key;   ///< the setting at fault
    const char* what;  ///< what is required of it
  };
  /// The first setting that breaks a rule (a range, rho_min <= rho <= rho_max, the adaptive-rho
  /// interval a multiple of the check interval), or nothing.
  std::optional<Problem> firstProblem() const;
  /// Throws std::invalid_argument describing firstProblem(), if any.
  void validate() const;
};

enum class SolveStatus {
  Solved,            ///< both residuals within tolerance, or an accepted (KKT-checked) polish
  MaxIterations,     ///< stopped at max_iterations; the iterate is the best guess, not a solution
  PrimalInfeasible,  ///< no x satisfies the constraints; see primalInfeasibilityCertificate()
  DualInfeasible,    ///< the objective is unbounded below; see dualInfeasibilityCertificate()
  NonConvex,         ///< P + sigma I + A' rho A could not be factored (P not positive semi-definite)
  InvalidInput,      ///< wrong size, non-finite value, asymmetric P or l > u; see inputError()
};

const char* toString(SolveStatus status);

struct SolveResult {
  SolveStatus status = SolveStatus::InvalidInput;
  int iterations = 0;            ///< ADMM iterations of this solve
  double objective = 0.0;        ///< 1/2 x'Px + q'x at the returned x
  double primal_residual = 0.0;  ///< ||A x - z||_inf, unscaled
  double dual_residual = 0.0;    ///< ||P x + q + A' y||_inf, unscaled
  bool polished = false;         ///< the solution is the accepted polish (exact on its active set)
  int polish_attempts = 0;       ///< active sets tried
  int factorizations = 0;        ///< factorisations during this solve
  double rho = 0.0;              ///< step size at the end of this solve
};

class AdmmSolver {
 public:
  AdmmSolver(Eigen::Index num_variables, Eigen::Index num_constraints, const AdmmSettings& settings = {});

  Eigen::Index numVariables() const { return n_; }
  Eigen::Index numConstraints() const { return m_; }
  const AdmmSettings& settings() const { return settings_; }

  /// Sets P (full and symmetric) and A. Returns false, and makes solve() report InvalidInput,
  /// when a size is wrong, an entry is not finite or P is not symmetric.
  bool setMatrices(const Matrix& P, const Matrix& A);
  /// Sets A only (P unchanged).
  bool setConstraintMatrix(const Matrix& A);
  /// Sets q, l and u. Returns false (InvalidInput) on a wrong size, NaN, an infinite q, or l > u.
  bool setVectors(const Vector& q, const Vector& l, const Vector& u);
  /// Convenience: all of a DenseQp.
  bool setProblem(const DenseQp& qp);

  /// Starts the next solve from this primal point (z = A x, the duals are kept). False (and
  /// nothing changed) on a wrong size or a non-finite entry.
  bool warmStart(const Vector& x);
  /// Starts the next solve from this primal-dual point (z = A x).
  bool warmStart(const Vector& x, const Vector& y);
  /// Starts the next solve from zero with the initial rho (a cold start).
  void resetIterates();

  /// Runs ADMM from the current iterates. Allocates nothing.
  SolveResult solve();

  const Vector& solution() const { return x_out_; }      ///< x of the last solve
  const Vector& dualSolution() const { return y_out_; }  ///< y of the last solve (0 on free rows)
  /// After PrimalInfeasible: y with ||A'y||_inf ~ 0 and u'max(y,0) + l'min(y,0) < 0, ||y||_inf = 1.
  const Vector& primalInfeasibilityCertificate() const { return primal_certificate_; }
  /// After DualInfeasible: x with P x ~ 0, q'x < 0 and A x in the recession cone, ||x||_inf = 1.
  const Vector& dualInfeasibilityCertificate() const { return dual_certificate_; }
  /// Why the last input was rejected ("" when it was accepted).
  const char* inputError() const;

 private:
  enum class RowKind : unsigned char { Free, Inequality, Equality };

  struct Residuals {
    double primal = 0.0, primal_scale = 0.0;  // unscaled
    double dual = 0.0, dual_scale = 0.0;      // unscaled
    double primal_scaled = 0.0, primal_scale_scaled = 0.0;
    double dual_scaled = 0.0, dual_scale_scaled = 0.0;
    bool primal_rows_converged = false;  // every row within eps_abs + eps_rel * its own scale
  };

  bool rejectMatrices(const char* why);
  bool rejectVectors(const char* why);
  void prepare();
  void classifyRows();
  void compactRows();
  bool factor();
  void scatterIterates();
  void gatherIterates();
  Residuals computeResiduals();
  bool converged(const Residuals& r) const;
  bool primalInfeasible();
  bool dualInfeasible();
  void adaptRho(const Residuals& r);
  void setRhoVector();
  CompactProblem compactView() const;
  /// Polishes; on acceptance the polished point becomes the iterate, `residuals` its residuals.
  bool acceptPolish(const CompactProblem& view, Residuals& residuals);
  double objectiveOf(const Vector& x_unscaled);

  AdmmSettings settings_;
  Eigen::Index n_, m_;

  // The problem as given (unscaled, full row set).
  Matrix P_, A_;
  Vector q_, l_, u_;
  const char* matrices_error_ = "no matrices set";
  const char* vectors_error_ = "no vectors set";

  // Scaled problem (full row set).
  RuizScaling scaling_;
  Matrix P_s_, A_s_;
  Vector q_s_, l_s_, u_s_;
  std::vector<RowKind> kind_;

  // Active (non-free) rows, inequalities first, then equalities: row k of the compact arrays is
  // row active_[k] of the problem.
  std::vector<Eigen::Index> active_;
  Eigen::Index m_act_ = 0, m_ineq_ = 0;
  Matrix A_c_;  // m x n, top m_act_ rows used
  Vector l_c_, u_c_, rho_c_, rho_inv_c_;
  Vector e_inv_c_;              // 1/E of each compact row: back to unscaled row units
  Vector d_unscale_;            // 1/(c D): a dual residual entry back to unscaled units
  Matrix gram_ineq_, gram_eq_;  // lower triangles of A_c' A_c over each kind
  Matrix kkt_;                  // P_s + sigma I + A_c' diag(rho) A_c (lower triangle)
  Eigen::LLT<Matrix> llt_;

  // Iterates of the scaled problem (compact rows).
  double rho_;
  Vector x_, x_prev_, xt_, rhs_;
  Vector z_, zt_, y_, y_prev_, w_;
  Vector ax_, px_, aty_, delta_n_, delta_m_;

  // Unscaled iterates of the last solve on the full row set: the outputs, and the bridge that
  // carries the warm start across a change of scaling or of the active rows.
  Vector x_out_, z_out_, y_out_;
  Vector primal_certificate_, dual_certificate_;

  ActiveSetPolisher polisher_;

  bool matrices_dirty_ = true;  // scaling must be recomputed
  bool vectors_dirty_ = true;   // scaled vectors must be recomputed
  bool rows_dirty_ = true;      // compact rows and Gram matrices must be rebuilt
  bool factor_dirty_ = true;    // the KKT matrix must be refactored
  bool iterates_stale_ = true;  // compact iterates must be rebuilt from the unscaled ones
  bool factor_ok_ = false;
  int factorizations_ = 0;
};

}  // namespace slopenav::qp
