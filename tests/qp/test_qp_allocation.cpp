#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "random_qps.hpp"
#include "slopenav/qp/admm_solver.hpp"

namespace slopenav::qp {
namespace {

TEST(AdmmSolverAllocation, CounterSeesEigenAllocations) {
  const long before = slopenav::testing::allocationCount();
  Vector v = Vector::Zero(100);
  EXPECT_GT(slopenav::testing::allocationCount(), before);
  EXPECT_EQ(v.size(), 100);
}

TEST(AdmmSolverAllocation, SolveAndUpdatesAllocateNothing) {
  Rng rng(31);
  const DenseQp qp = testing::randomFeasibleQp(rng, 30, 60, 30, 0.7);
  const DenseQp other = testing::randomFeasibleQp(rng, 30, 60, 30, 0.7);
  AdmmSettings settings;
  settings.polish = true;
  AdmmSolver solver(30, qp.numConstraints(), settings);
  ASSERT_TRUE(solver.setProblem(qp));
  ASSERT_EQ(solver.solve().status, SolveStatus::Solved);
  const long before = slopenav::testing::allocationCount();
  for (int k = 0; k < 5; ++k) {
    // Vectors, matrices (new scaling, Gram matrices, factorisation), warm and cold starts.
    ASSERT_TRUE(solver.setVectors(k % 2 ? qp.q : other.q, k % 2 ? qp.l : other.l, k % 2 ? qp.u : other.u));
    ASSERT_TRUE(solver.setMatrices(k % 2 ? qp.P : other.P, k % 2 ? qp.A : other.A));
    const SolveResult r = solver.solve();
    EXPECT_NE(r.status, SolveStatus::InvalidInput);
    solver.warmStart(qp.q);
    solver.solve();
    solver.resetIterates();
    solver.solve();
  }
  EXPECT_EQ(slopenav::testing::allocationCount(), before);
}

}  // namespace
}  // namespace slopenav::qp
