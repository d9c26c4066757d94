#include <gtest/gtest.h>

#include <vector>

#include "slopenav/common/rng.hpp"
#include "slopenav/control/mpc_problem.hpp"
#include "slopenav/qp/admm_solver.hpp"

namespace slopenav::control {
namespace {

Vec3 randomVec(Rng& rng, double scale) { return scale * Vec3(rng.normal(), rng.normal(), rng.normal()); }

KinematicState randomState(Rng& rng) {
  return {randomVec(rng, 2.0), randomVec(rng, 1.5), randomVec(rng, 2.0)};
}

// The eq.-11 cost of the jerks U, evaluated by rolling the model forward step by step: the
// brute-force reference for the condensed matrices.
double eq11Cost(const MpcConfig& c, const KinematicState& x0, const std::vector<Vec3>& refs,
                const qp::Vector& U) {
  const MpcWeights& w = c.weights;
  KinematicState s = x0;
  double cost = 0.0;
  for (int n = 1; n <= c.horizon_steps; ++n) {
    const Vec3 u = U.segment<3>(3 * (n - 1));
    s = advance(s, u, c.step);
    const Vec3 e = refs[static_cast<std::size_t>(n - 1)] - s.position;
    cost += e.cwiseProduct(w.position).dot(e) + u.cwiseProduct(w.jerk).dot(u);
  }
  cost += s.velocity.cwiseProduct(w.terminal_velocity).dot(s.velocity);
  cost += s.acceleration.cwiseProduct(w.terminal_acceleration).dot(s.acceleration);
  for (int n = 0; n + 1 < c.horizon_steps; ++n) {
    const Vec3 du = U.segment<3>(3 * (n + 1)) - U.segment<3>(3 * n);
    cost += du.cwiseProduct(w.jerk_change).dot(du);
  }
  return cost;
}

MpcConfig weightedConfig() {
  MpcConfig c;
  // Distinct weights per axis so that a mix-up of axes or terms cannot cancel out.
  c.weights.position = Vec3(200.0, 150.0, 300.0);
  c.weights.jerk = Vec3(0.01, 0.02, 0.0);
  c.weights.jerk_change = Vec3(0.2, 0.3, 0.5);
  c.weights.terminal_velocity = Vec3(10.0, 12.0, 8.0);
  c.weights.terminal_acceleration = Vec3(10.0, 5.0, 7.0);
  return c;
}

TEST(MpcProblem, CondensedCostEqualsTheRolledOutEq11Cost) {
  const MpcConfig c = weightedConfig();
  MpcProblem problem(c, 4);
  RowRelaxation none;
  none.resize(c.horizon_steps, 4);
  Rng rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const KinematicState x0 = randomState(rng);
    std::vector<Vec3> refs(static_cast<std::size_t>(c.horizon_steps));
    for (auto& r : refs) r = randomVec(rng, 3.0);
    problem.setVectors(x0, refs, none);
    qp::Vector U(problem.numVariables());
    for (Eigen::Index i = 0; i < U.size(); ++i) U[i] = 20.0 * rng.normal();
    const double condensed =
        0.5 * U.dot(problem.hessian() * U) + problem.gradient().dot(U) + problem.costConstant(x0, refs);
    const double reference = eq11Cost(c, x0, refs, U);
    EXPECT_NEAR(condensed, reference, 1e-9 * std::max(1.0, reference)) << "trial " << trial;
  }
}

TEST(MpcProblem, RowsEvaluateThePredictedStatesAndCorridor) {
  const MpcConfig c = weightedConfig();
  MpcProblem problem(c, 3);
  const std::vector<msgs::Halfspace> faces = {{Vec3(1, 0, 0), 2.0}, {Vec3(0, 0.6, 0.8), 1.5}};
  ASSERT_TRUE(problem.setCorridor(faces));
  RowRelaxation none;
  none.resize(c.horizon_steps, 3);
  Rng rng(4);
  const KinematicState x0 = randomState(rng);
  problem.setVectors(x0, std::vector<Vec3>(static_cast<std::size_t>(c.horizon_steps), Vec3::Zero()), none);
  qp::Vector U(problem.numVariables());
  for (Eigen::Index i = 0; i < U.size(); ++i) U[i] = 10.0 * rng.normal();
  std::vector<KinematicState> states(static_cast<std::size_t>(c.horizon_steps + 1));
  problem.predict(x0, U, states);
  const qp::Vector AU = problem.constraintMatrix() * U;
  const int N = c.horizon_steps;
  for (int n = 1; n <= N; ++n) {
    const KinematicState& s = states[static_cast<std::size_t>(n)];
    for (int axis = 0; axis < 3; ++axis) {
      // Row value minus the row's bound offset is the state itself: check through the bounds.
      const int v_row = 3 * (n - 1) + axis;
      EXPECT_NEAR(AU[v_row] - problem.upper()[v_row], s.velocity[axis] - c.limits.velocity[axis], 1e-9);
      const int a_row = 3 * N + v_row;
      EXPECT_NEAR(AU[a_row] - problem.upper()[a_row], s.acceleration[axis] - c.limits.accelerationMax(axis),
                  1e-9);
    }
    for (int i = 0; i < 2; ++i) {
      const int row = problem.corridorRow(n, i);
      EXPECT_NEAR(AU[row] - problem.upper()[row],
                  faces[static_cast<std::size_t>(i)].signedDistance(s.position), 1e-9);
    }
    // The unused third face is a free row.
    const int unused = problem.corridorRow(n, 2);
    EXPECT_TRUE(qp::isLowerInfinite(problem.lower()[unused]) && qp::isUpperInfinite(problem.upper()[unused]));
    EXPECT_EQ(problem.constraintMatrix().row(unused).cwiseAbs().maxCoeff(), 0.0);
  }
  EXPECT_FALSE(problem.setCorridor(std::vector<msgs::Halfspace>(4)));  // over capacity
}

TEST(MpcProblem, JerkChangeTermIsCoupledBetweenConsecutiveJerks) {
  // Only the jerk-change weight on: the Hessian must be exactly 2 R_c D'D per axis, i.e. 2 R_c
  // (ends) or 4 R_c (interior) on the diagonal and -2 R_c between u_n and u_{n+1} of one axis.
  MpcConfig c;
  c.weights.position.setZero();
  c.weights.jerk.setZero();
  c.weights.terminal_velocity.setZero();
  c.weights.terminal_acceleration.setZero();
  c.weights.jerk_change = Vec3(0.2, 0.3, 0.7);
  const MpcProblem problem(c, 1);
  const qp::Matrix& P = problem.hessian();
  const int N = c.horizon_steps;
  for (int i = 0; i < 3 * N; ++i) {
    for (int j = 0; j < 3 * N; ++j) {
      const int ki = i / 3, kj = j / 3, ai = i % 3, aj = j % 3;
      const double rc = c.weights.jerk_change[ai];
      double expected = 0.0;
      if (ai == aj && ki == kj) expected = (ki == 0 || ki == N - 1) ? 2.0 * rc : 4.0 * rc;
      if (ai == aj && std::abs(ki - kj) == 1) expected = -2.0 * rc;
      EXPECT_DOUBLE_EQ(P(i, j), expected) << "entry " << i << ", " << j;
    }
  }
}

TEST(MpcProblem, TheCoupledSolutionDiffersFromTheDiagonalOnlyVariant) {
  // The released code reads one triangle of the jerk-change matrix and so keeps only its diagonal
  // (a plain jerk weight). Solve both variants of the same tracking problem: the true coupling
  // changes the optimum, so the diagonal variant's plan costs more under the eq.-11 cost.
  const MpcConfig c;
  MpcProblem problem(c, 1);
  RowRelaxation none;
  none.resize(c.horizon_steps, 1);
  const KinematicState x0{Vec3::Zero(), Vec3(1.0, 0.0, 0.0), Vec3::Zero()};
  std::vector<Vec3> refs;
  for (int n = 1; n <= c.horizon_steps; ++n) refs.emplace_back(0.1 * n + 0.3 * std::sin(0.5 * n), 0.5, 0.0);
  problem.setVectors(x0, refs, none);
  qp::Matrix P_diagonal = problem.hessian();
  for (int k = 0; k + 1 < c.horizon_steps; ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      const double coupling = -2.0 * c.weights.jerk_change[axis];
      P_diagonal(3 * k + axis, 3 * (k + 1) + axis) -= coupling;
      P_diagonal(3 * (k + 1) + axis, 3 * k + axis) -= coupling;
    }
  }
  qp::AdmmSettings tight;
  tight.eps_abs = tight.eps_rel = 1e-8;
  tight.max_iterations = 50000;
  tight.polish = true;
  auto solve = [&](const qp::Matrix& P) {
    qp::AdmmSolver solver(problem.numVariables(), problem.numConstraints(), tight);
    EXPECT_TRUE(solver.setMatrices(P, problem.constraintMatrix()));
    EXPECT_TRUE(solver.setVectors(problem.gradient(), problem.lower(), problem.upper()));
    EXPECT_EQ(solver.solve().status, qp::SolveStatus::Solved);
    return qp::Vector(solver.solution());
  };
  const qp::Vector coupled = solve(problem.hessian());
  const qp::Vector diagonal = solve(P_diagonal);
  EXPECT_GT((coupled - diagonal).cwiseAbs().maxCoeff(), 1.0);  // m/s^3
  // Each is optimal for its own cost, so the coupled one costs less under the true cost.
  auto cost = [&](const qp::Vector& U) {
    return 0.5 * U.dot(problem.hessian() * U) + problem.gradient().dot(U);
  };
  EXPECT_LT(cost(coupled), cost(diagonal));
}

}  // namespace
}  // namespace slopenav::control
