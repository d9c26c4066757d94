#include "slopenav/qp/ipopt_reference.hpp"

#include <IpStdCInterface.h>

#include <algorithm>
#include <string>
#include <vector>

namespace slopenav::qp {

namespace {

constexpr double kIpoptInfinity = 1e19;  // Ipopt's default nlp_*_bound_inf

struct Problem {
  const DenseQp* qp = nullptr;
  std::vector<Eigen::Index> rows;  // constrained rows of the QP (free rows left out)
  std::vector<int> jac_row, jac_col;
  std::vector<int> hess_row, hess_col;
  int iterations = 0;
};

Problem& problemOf(UserDataPtr data) { return *static_cast<Problem*>(data); }

Eigen::Map<const Vector> viewOf(const Number* x, Index n) { return {x, n}; }

Bool evalF(Index n, Number* x, Bool, Number* value, UserDataPtr data) {
  *value = problemOf(data).qp->objective(viewOf(x, n));
  return TRUE;
}

Bool evalGradF(Index n, Number* x, Bool, Number* grad, UserDataPtr data) {
  const DenseQp& qp = *problemOf(data).qp;
  Eigen::Map<Vector>(grad, n) = qp.P * viewOf(x, n) + qp.q;
  return TRUE;
}

Bool evalG(Index n, Number* x, Bool, Index m, Number* g, UserDataPtr data) {
  const Problem& p = problemOf(data);
  const auto xv = viewOf(x, n);
  for (Index i = 0; i < m; ++i) g[i] = p.qp->A.row(p.rows[static_cast<std::size_t>(i)]).dot(xv);
  return TRUE;
}

Bool evalJacG(Index, Number*, Bool, Index, Index nele, Index* row, Index* col, Number* values,
              UserDataPtr data) {
  const Problem& p = problemOf(data);
  for (Index k = 0; k < nele; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    if (values == nullptr) {
      row[k] = p.jac_row[ks];
      col[k] = p.jac_col[ks];
    } else {
      values[k] = p.qp->A(p.rows[static_cast<std::size_t>(p.jac_row[ks])], p.jac_col[ks]);
    }
  }
  return TRUE;
}

Bool evalH(Index, Number*, Bool, Number obj_factor, Index, Number*, Bool, Index nele, Index* row, Index* col,
           Number* values, UserDataPtr data) {
  const Problem& p = problemOf(data);
  for (Index k = 0; k < nele; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    if (values == nullptr) {
      row[k] = p.hess_row[ks];
      col[k] = p.hess_col[ks];
    } else {
      values[k] = obj_factor * p.qp->P(p.hess_row[ks], p.hess_col[ks]);
    }
  }
  return TRUE;
}

Bool countIteration(Index, Index iter_count, Number, Number, Number, Number, Number, Number, Number, Number,
                    Index, UserDataPtr data) {
  problemOf(data).iterations = iter_count;
  return TRUE;
}

void setOption(IpoptProblem ipopt, const char* key, const char* value) {
  std::string k = key, v = value;
  AddIpoptStrOption(ipopt, k.data(), v.data());
}
void setOption(IpoptProblem ipopt, const char* key, double value) {
  std::string k = key;
  AddIpoptNumOption(ipopt, k.data(), value);
}
void setOption(IpoptProblem ipopt, const char* key, int value) {
  std::string k = key;
  AddIpoptIntOption(ipopt, k.data(), value);
}

double toIpoptBound(double b) { return std::clamp(b, -2.0 * kIpoptInfinity, 2.0 * kIpoptInfinity); }

}  // namespace

ReferenceSolution solveWithIpopt(const DenseQp& qp, double tolerance, int max_iterations) {
  const auto n = static_cast<Index>(qp.numVariables());
  Problem p;
  p.qp = &qp;
  std::vector<Number> g_l, g_u;
  for (Eigen::Index i = 0; i < qp.numConstraints(); ++i) {
    if (isLowerInfinite(qp.l[i]) && isUpperInfinite(qp.u[i])) continue;
    p.rows.push_back(i);
    g_l.push_back(toIpoptBound(qp.l[i]));
    g_u.push_back(toIpoptBound(qp.u[i]));
  }
  const auto m = static_cast<Index>(p.rows.size());
  for (Index i = 0; i < m; ++i) {
    for (Index j = 0; j < n; ++j) {
      if (qp.A(p.rows[static_cast<std::size_t>(i)], j) != 0.0) {
        p.jac_row.push_back(i);
        p.jac_col.push_back(j);
      }
    }
  }
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j <= i; ++j) {
      if (qp.P(i, j) != 0.0) {
        p.hess_row.push_back(i);
        p.hess_col.push_back(j);
      }
    }
  }
  std::vector<Number> x_l(static_cast<std::size_t>(n), -2.0 * kIpoptInfinity);
  std::vector<Number> x_u(static_cast<std::size_t>(n), 2.0 * kIpoptInfinity);
  IpoptProblem ipopt = CreateIpoptProblem(
      n, x_l.data(), x_u.data(), m, g_l.data(), g_u.data(), static_cast<Index>(p.jac_row.size()),
      static_cast<Index>(p.hess_row.size()), 0, &evalF, &evalG, &evalGradF, &evalJacG, &evalH);
  ReferenceSolution result;
  if (ipopt == nullptr) return result;
  setOption(ipopt, "print_level", 0);
  setOption(ipopt, "sb", "yes");
  setOption(ipopt, "tol", tolerance);
  setOption(ipopt, "constr_viol_tol", tolerance);
  setOption(ipopt, "bound_relax_factor", 1e-12);
  setOption(ipopt, "max_iter", max_iterations);
  setOption(ipopt, "mu_strategy", "adaptive");
  setOption(ipopt, "hessian_constant", "yes");
  setOption(ipopt, "jac_c_constant", "yes");
  setOption(ipopt, "jac_d_constant", "yes");
  SetIntermediateCallback(ipopt, &countIteration);
  result.x = Vector::Zero(n);
  Number objective = 0.0;
  const ApplicationReturnStatus status =
      IpoptSolve(ipopt, result.x.data(), nullptr, &objective, nullptr, nullptr, nullptr, &p);
  FreeIpoptProblem(ipopt);
  result.return_code = static_cast<int>(status);
  result.iterations = p.iterations;
  result.objective = qp.objective(result.x);
  switch (status) {
    case Solve_Succeeded:
    case Solved_To_Acceptable_Level:
      result.outcome = ReferenceSolution::Outcome::Solved;
      break;
    case Infeasible_Problem_Detected:
      result.outcome = ReferenceSolution::Outcome::Infeasible;
      break;
    case Diverging_Iterates:
      result.outcome = ReferenceSolution::Outcome::Unbounded;
      break;
    default:
      result.outcome = ReferenceSolution::Outcome::Failed;
      break;
  }
  return result;
}

}  // namespace slopenav::qp
