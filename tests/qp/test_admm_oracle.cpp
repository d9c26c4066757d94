// The ADMM solver against an independent solver (Ipopt, interior point) on randomised QPs: the
// MPC's own QPs (built by the controller's problem builder from random states, references and
// corridors) and generic convex ones; and on infeasible and unbounded problems, where both must
// say so.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "random_qps.hpp"
#include "slopenav/common/stats.hpp"
#include "slopenav/control/mpc_problem.hpp"
#include "slopenav/qp/admm_solver.hpp"
#include "slopenav/qp/ipopt_reference.hpp"

namespace slopenav::qp {
namespace {

using Outcome = ReferenceSolution::Outcome;

constexpr double kObjectiveTolerance = 1e-4;  // relative
constexpr double kViolationTolerance = 1e-4;

struct Agreement {
  std::vector<double> iterations;
  double worst_relative_objective = 0.0;
  double worst_violation = 0.0;
  int polished = 0;

  void print(const char* what) const {
    std::printf(
        "[ oracle   ] %s: %zu QPs, ADMM iterations median %.0f, p99 %.0f, max %.0f, polished %d; "
        "worst relative objective error %.2e, worst violation %.2e\n",
        what, iterations.size(), median(iterations), quantile(iterations, 0.99),
        *std::max_element(iterations.begin(), iterations.end()), polished, worst_relative_objective,
        worst_violation);
  }
};

void compareWithIpopt(const DenseQp& qp, const ReferenceSolution& ref, const AdmmSettings& settings,
                      Agreement& agreement, int index) {
  AdmmSolver solver(qp.numVariables(), qp.numConstraints(), settings);
  ASSERT_TRUE(solver.setProblem(qp)) << solver.inputError();
  const SolveResult ours = solver.solve();
  ASSERT_EQ(ref.outcome, Outcome::Solved)
      << "Ipopt failed on QP " << index << " (code " << ref.return_code << ")";
  ASSERT_EQ(ours.status, SolveStatus::Solved) << "QP " << index << ": " << toString(ours.status);
  const double relative = std::abs(ours.objective - ref.objective) / std::max(1.0, std::abs(ref.objective));
  const double violation = qp.constraintViolation(solver.solution());
  EXPECT_LT(relative, kObjectiveTolerance)
      << "QP " << index << ": ours " << ours.objective << ", Ipopt " << ref.objective;
  EXPECT_LT(violation, kViolationTolerance) << "QP " << index;
  agreement.iterations.push_back(ours.iterations);
  agreement.worst_relative_objective = std::max(agreement.worst_relative_objective, relative);
  agreement.worst_violation = std::max(agreement.worst_violation, violation);
  agreement.polished += ours.polished ? 1 : 0;
}

// An MPC QP as the controller builds it: a corridor of 6 box faces and up to 14 random cuts
// around a state inside it, the references along a random line out of it.
DenseQp randomMpcQp(Rng& rng, control::MpcProblem& problem) {
  const control::MpcConfig& c = problem.config();
  const Vec3 centre(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(0, 3));
  std::vector<msgs::Halfspace> faces;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 n = Vec3::Zero();
    n[axis] = 1.0;
    const double half = rng.uniform(0.8, 1.5);
    faces.push_back({n, n.dot(centre) + half});
    faces.push_back({-n, -n.dot(centre) + half});
  }
  const int cuts = static_cast<int>(rng.uniformIndex(15));
  for (int k = 0; k < cuts; ++k) {
    const Vec3 n = Vec3(rng.normal(), rng.normal(), 0.5 * rng.normal()).normalized();
    faces.push_back({n, n.dot(centre) + rng.uniform(0.4, 1.5)});
  }
  EXPECT_TRUE(problem.setCorridor(faces));
  control::KinematicState x0;
  x0.position = centre + Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.1, 0.1));
  x0.velocity = Vec3(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-0.5, 0.5));
  x0.acceleration = Vec3(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-2, 2));
  const Vec3 heading = Vec3(rng.normal(), rng.normal(), 0.3 * rng.normal()).normalized();
  const double spacing = rng.uniform(0.0, 0.4);
  std::vector<Vec3> refs;
  for (int n = 0; n < c.horizon_steps; ++n) refs.push_back(x0.position + heading * spacing * n);
  control::RowRelaxation none;
  none.resize(c.horizon_steps, problem.faceCapacity());
  problem.setVectors(x0, refs, none);
  return problem.qp();
}

TEST(AdmmOracle, AgreesWithIpoptOnMpcQps) {
  // The controller's solver settings, but with room for cold starts: in closed loop the solver is
  // warm and needs a handful of iterations; these random problems all start from zero.
  control::MpcConfig config;
  config.solver.max_iterations = 10000;
  control::MpcProblem problem(config, config.corridor_face_capacity);
  Rng rng(101);
  Agreement agreement;
  int infeasible = 0;
  for (int index = 0; index < 200; ++index) {
    const DenseQp qp = randomMpcQp(rng, problem);
    const ReferenceSolution ref = solveWithIpopt(qp);
    if (ref.outcome == Outcome::Infeasible) {
      // A random state that cannot stay inside its random corridor: both must say so.
      ++infeasible;
      AdmmSolver solver(qp.numVariables(), qp.numConstraints(), config.solver);
      ASSERT_TRUE(solver.setProblem(qp));
      EXPECT_EQ(solver.solve().status, SolveStatus::PrimalInfeasible) << "QP " << index;
      continue;
    }
    compareWithIpopt(qp, ref, config.solver, agreement, index);
    if (::testing::Test::HasFatalFailure()) return;
  }
  agreement.print("MPC QPs, controller settings, cold starts");
  std::printf("[ oracle   ] %d of the MPC QPs were infeasible for both solvers\n", infeasible);
}

TEST(AdmmOracle, AgreesWithIpoptOnGenericConvexQps) {
  Rng rng(102);
  AdmmSettings settings;
  settings.polish = true;
  settings.eps_abs = settings.eps_rel = 1e-5;
  settings.max_iterations = 20000;
  Agreement agreement;
  for (int index = 0; index < 100; ++index) {
    const auto n = static_cast<Eigen::Index>(5 + rng.uniformIndex(30));
    const auto m = static_cast<Eigen::Index>(5 + rng.uniformIndex(50));
    const auto rank = static_cast<Eigen::Index>(1 + rng.uniformIndex(static_cast<std::uint64_t>(n)));
    const DenseQp qp = testing::randomFeasibleQp(rng, n, m, rank, rng.uniform(0.3, 1.0));
    compareWithIpopt(qp, solveWithIpopt(qp), settings, agreement, index);
    if (::testing::Test::HasFatalFailure()) return;
  }
  agreement.print("generic convex QPs");
}

TEST(AdmmOracle, BothFindTheInfeasibleAndUnboundedProblems) {
  Rng rng(103);
  for (int index = 0; index < 10; ++index) {
    const DenseQp qp = testing::randomPrimalInfeasibleQp(rng, 12, 20);
    AdmmSolver solver(qp.numVariables(), qp.numConstraints());
    ASSERT_TRUE(solver.setProblem(qp));
    EXPECT_EQ(solver.solve().status, SolveStatus::PrimalInfeasible) << index;
    EXPECT_EQ(solveWithIpopt(qp).outcome, Outcome::Infeasible) << index;
  }
  // An interior-point method has no unboundedness test: Ipopt's iterates just run away, so it is
  // given a short budget and must not claim an optimum.
  for (int index = 0; index < 5; ++index) {
    const DenseQp qp = testing::randomUnboundedQp(rng, 10, 6);
    AdmmSolver solver(qp.numVariables(), qp.numConstraints());
    ASSERT_TRUE(solver.setProblem(qp));
    EXPECT_EQ(solver.solve().status, SolveStatus::DualInfeasible) << index;
    EXPECT_NE(solveWithIpopt(qp, 1e-10, 100).outcome, Outcome::Solved) << index;
  }
}

}  // namespace
}  // namespace slopenav::qp
