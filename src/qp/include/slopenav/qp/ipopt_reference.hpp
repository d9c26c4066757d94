#pragma once
// An independent solution of a DenseQp by Ipopt (a primal-dual interior-point method), used as
// the oracle for the ADMM solver in the tests and in the benchmark. It lives in its own library
// (slopenav::qp_reference) so that the solver itself depends on nothing but Eigen.

#include "slopenav/qp/dense_qp.hpp"

namespace slopenav::qp {

struct ReferenceSolution {
  enum class Outcome {
    Solved,      ///< converged to the requested tolerance
    Infeasible,  ///< Ipopt found the constraints infeasible
    Unbounded,   ///< the iterates diverged (objective unbounded below)
    Failed,      ///< any other ending (iteration limit, numerical trouble)
  };
  Outcome outcome = Outcome::Failed;
  Vector x;
  double objective = 0.0;
  int iterations = 0;
  int return_code = 0;  ///< Ipopt's ApplicationReturnStatus
};

/// Solves with Ipopt to `tolerance` (its overall optimality tolerance) in at most `max_iterations`
/// interior-point iterations. Free rows are left out; Ipopt's own bound relaxation is turned down
/// to 1e-12 so the constraints hold tightly.
ReferenceSolution solveWithIpopt(const DenseQp& qp, double tolerance = 1e-10, int max_iterations = 3000);

}  // namespace slopenav::qp
