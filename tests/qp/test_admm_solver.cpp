#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "random_qps.hpp"
#include "slopenav/common/config.hpp"
#include "slopenav/qp/admm_solver.hpp"

namespace slopenav::qp {
namespace {

using testing::randomFeasibleQp;
using testing::randomPrimalInfeasibleQp;
using testing::randomUnboundedQp;

constexpr double kInf = std::numeric_limits<double>::infinity();

AdmmSettings tightSettings() {
  AdmmSettings s;
  s.eps_abs = 1e-7;
  s.eps_rel = 1e-7;
  s.max_iterations = 20000;
  return s;
}

bool bitwiseEqual(const Vector& a, const Vector& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

TEST(AdmmSolver, SolvesATwoVariableQpWithAnActiveConstraint) {
  // min 1/2 (x1^2 + x2^2) - x1 - x2  s.t.  x1 + x2 <= 1: the optimum is (0.5, 0.5), cost -0.75.
  DenseQp qp;
  qp.P = Matrix::Identity(2, 2);
  qp.q = Vector::Constant(2, -1.0);
  qp.A = Matrix::Ones(1, 2);
  qp.l = Vector::Constant(1, -kInf);
  qp.u = Vector::Constant(1, 1.0);
  AdmmSolver solver(2, 1, tightSettings());
  ASSERT_TRUE(solver.setProblem(qp));
  const SolveResult r = solver.solve();
  ASSERT_EQ(r.status, SolveStatus::Solved);
  EXPECT_NEAR(solver.solution()[0], 0.5, 1e-6);
  EXPECT_NEAR(solver.solution()[1], 0.5, 1e-6);
  EXPECT_NEAR(r.objective, -0.75, 1e-6);
  // The multiplier of the active row makes the Lagrangian stationary: x - 1 + y = 0.
  EXPECT_NEAR(solver.dualSolution()[0], 0.5, 1e-5);
}

TEST(AdmmSolver, SolvesEqualityConstraints) {
  // min 1/2 ||x||^2 s.t. x1 + 2 x2 + 3 x3 = 14: x = 14 a / ||a||^2 = (1, 2, 3).
  DenseQp qp;
  qp.P = Matrix::Identity(3, 3);
  qp.q = Vector::Zero(3);
  qp.A = (Matrix(1, 3) << 1, 2, 3).finished();
  qp.l = Vector::Constant(1, 14.0);
  qp.u = Vector::Constant(1, 14.0);
  AdmmSolver solver(3, 1, tightSettings());
  ASSERT_TRUE(solver.setProblem(qp));
  ASSERT_EQ(solver.solve().status, SolveStatus::Solved);
  EXPECT_NEAR((solver.solution() - Vector::LinSpaced(3, 1, 3)).cwiseAbs().maxCoeff(), 0.0, 1e-6);
}

TEST(AdmmSolver, DetectsPrimalInfeasibilityWithAValidCertificate) {
  Rng rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const DenseQp qp = randomPrimalInfeasibleQp(rng, 10, 15);
    AdmmSolver solver(qp.numVariables(), qp.numConstraints());
    ASSERT_TRUE(solver.setProblem(qp));
    const SolveResult r = solver.solve();
    ASSERT_EQ(r.status, SolveStatus::PrimalInfeasible) << "trial " << trial;
    // Check the certificate on the unscaled data: A'y ~ 0 and u'y+ + l'y- < 0.
    const Vector& y = solver.primalInfeasibilityCertificate();
    EXPECT_NEAR(y.cwiseAbs().maxCoeff(), 1.0, 1e-12);
    EXPECT_LT((qp.A.transpose() * y).cwiseAbs().maxCoeff(), 1e-3);
    double support = 0.0;
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      if (y[i] > 0.0) {
        ASSERT_TRUE(std::isfinite(qp.u[i]));
        support += qp.u[i] * y[i];
      } else if (y[i] < 0.0) {
        ASSERT_TRUE(std::isfinite(qp.l[i]));
        support += qp.l[i] * y[i];
      }
    }
    EXPECT_LT(support, -1e-3) << "trial " << trial;
  }
}

TEST(AdmmSolver, DetectsDualInfeasibilityWithAValidCertificate) {
  Rng rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    const DenseQp qp = randomUnboundedQp(rng, 8, 5);
    AdmmSolver solver(qp.numVariables(), qp.numConstraints());
    ASSERT_TRUE(solver.setProblem(qp));
    const SolveResult r = solver.solve();
    ASSERT_EQ(r.status, SolveStatus::DualInfeasible) << "trial " << trial;
    const Vector& d = solver.dualInfeasibilityCertificate();
    EXPECT_NEAR(d.cwiseAbs().maxCoeff(), 1.0, 1e-12);
    EXPECT_LT((qp.P * d).cwiseAbs().maxCoeff(), 1e-3);
    EXPECT_LT(qp.q.dot(d), -1e-3);
    const Vector ad = qp.A * d;
    for (Eigen::Index i = 0; i < ad.size(); ++i) {
      if (std::isfinite(qp.u[i])) {
        EXPECT_LT(ad[i], 1e-3);
      }
      if (std::isfinite(qp.l[i])) {
        EXPECT_GT(ad[i], -1e-3);
      }
    }
  }
}

// A sequence of neighbouring problems, as a controller sees them tick after tick.
std::vector<DenseQp> driftingSequence(std::uint64_t seed, int length) {
  Rng rng(seed);
  const DenseQp base = randomFeasibleQp(rng, 20, 30, 20, 0.5);
  std::vector<DenseQp> sequence;
  for (int k = 0; k < length; ++k) {
    DenseQp qp = base;
    const double phase = 0.05 * k;
    for (Eigen::Index i = 0; i < qp.q.size(); ++i) qp.q[i] += 0.3 * std::sin(phase + static_cast<double>(i));
    sequence.push_back(qp);
  }
  return sequence;
}

TEST(AdmmSolver, WarmStartReducesIterations) {
  const auto sequence = driftingSequence(21, 40);
  AdmmSettings settings;
  settings.check_interval = 5;
  settings.adaptive_rho_interval = 25;
  AdmmSolver warm(20, sequence[0].numConstraints(), settings);
  AdmmSolver cold(20, sequence[0].numConstraints(), settings);
  int warm_iterations = 0, cold_iterations = 0;
  for (const DenseQp& qp : sequence) {
    ASSERT_TRUE(warm.setProblem(qp));
    ASSERT_TRUE(cold.setProblem(qp));
    cold.resetIterates();
    const SolveResult w = warm.solve();
    const SolveResult c = cold.solve();
    ASSERT_EQ(w.status, SolveStatus::Solved);
    ASSERT_EQ(c.status, SolveStatus::Solved);
    warm_iterations += w.iterations;
    cold_iterations += c.iterations;
  }
  // The drift is small from one problem to the next, so the warm solver needs far fewer iterations.
  EXPECT_LT(warm_iterations, cold_iterations / 2)
      << "warm " << warm_iterations << " cold " << cold_iterations;
}

TEST(AdmmSolver, VectorUpdatesKeepTheFactorisation) {
  const auto sequence = driftingSequence(22, 5);
  AdmmSettings settings;
  settings.adaptive_rho = false;
  AdmmSolver solver(20, sequence[0].numConstraints(), settings);
  ASSERT_TRUE(solver.setProblem(sequence[0]));
  EXPECT_EQ(solver.solve().factorizations, 1);
  for (std::size_t k = 1; k < sequence.size(); ++k) {
    ASSERT_TRUE(solver.setVectors(sequence[k].q, sequence[k].l, sequence[k].u));
    EXPECT_EQ(solver.solve().factorizations, 0);
  }
  ASSERT_TRUE(solver.setConstraintMatrix(sequence[0].A * 1.5));
  EXPECT_EQ(solver.solve().factorizations, 1);
}

TEST(AdmmSolver, IsDeterministicBitwise) {
  const auto sequence = driftingSequence(23, 15);
  AdmmSolver a(20, sequence[0].numConstraints(), tightSettings());
  AdmmSolver b(20, sequence[0].numConstraints(), tightSettings());
  for (const DenseQp& qp : sequence) {
    ASSERT_TRUE(a.setProblem(qp));
    ASSERT_TRUE(b.setProblem(qp));
    const SolveResult ra = a.solve();
    const SolveResult rb = b.solve();
    EXPECT_EQ(ra.iterations, rb.iterations);
    EXPECT_TRUE(bitwiseEqual(a.solution(), b.solution()));
    EXPECT_TRUE(bitwiseEqual(a.dualSolution(), b.dualSolution()));
  }
}

TEST(AdmmSolver, FreePaddingRowsChangeNothing) {
  Rng rng(24);
  for (int trial = 0; trial < 10; ++trial) {
    const DenseQp qp = randomFeasibleQp(rng, 15, 20, 15, 0.6);
    // The same problem with free rows interleaved: zero rows and arbitrary rows alike.
    const Eigen::Index m = qp.numConstraints(), pad = 12;
    DenseQp padded = qp;
    padded.A = Matrix::Zero(m + pad, 15);
    padded.l = Vector::Constant(m + pad, -kInf);
    padded.u = Vector::Constant(m + pad, kInf);
    std::vector<Eigen::Index> original_row(static_cast<std::size_t>(m));
    Eigen::Index row = 0;
    for (Eigen::Index i = 0; i < m; ++i) {
      padded.A.row(row) = qp.A.row(i);
      padded.l[row] = qp.l[i];
      padded.u[row] = qp.u[i];
      original_row[static_cast<std::size_t>(i)] = row++;
      const Eigen::Index inserted = row - (i + 1);
      if (i % 2 == 0 && inserted < pad) {
        if (i % 4 == 0) padded.A.row(row) = testing::randomVector(rng, 15).transpose();  // free, not zero
        ++row;
      }
    }  // the remaining padding rows at the end stay zero and free
    AdmmSolver plain(15, m, tightSettings());
    AdmmSolver with_padding(15, m + pad, tightSettings());
    ASSERT_TRUE(plain.setProblem(qp));
    ASSERT_TRUE(with_padding.setProblem(padded));
    const SolveResult r1 = plain.solve();
    const SolveResult r2 = with_padding.solve();
    ASSERT_EQ(r1.status, SolveStatus::Solved);
    ASSERT_EQ(r2.status, SolveStatus::Solved);
    EXPECT_EQ(r1.iterations, r2.iterations);
    EXPECT_LT((plain.solution() - with_padding.solution()).cwiseAbs().maxCoeff(), 1e-12);
    for (Eigen::Index i = 0; i < m; ++i) {
      EXPECT_NEAR(plain.dualSolution()[i],
                  with_padding.dualSolution()[original_row[static_cast<std::size_t>(i)]], 1e-12);
    }
  }
}

TEST(AdmmSolver, RejectsNonFiniteAndInconsistentInput) {
  Rng rng(25);
  const DenseQp qp = randomFeasibleQp(rng, 6, 8, 6, 1.0);
  AdmmSolver solver(6, qp.numConstraints());
  EXPECT_EQ(solver.solve().status, SolveStatus::InvalidInput);  // nothing set yet
  ASSERT_TRUE(solver.setProblem(qp));
  ASSERT_EQ(solver.solve().status, SolveStatus::Solved);
  const Vector good = solver.solution();

  auto expectRejected = [&](bool accepted, const char* what) {
    EXPECT_FALSE(accepted) << what;
    EXPECT_STRNE(solver.inputError(), "") << what;
    const SolveResult r = solver.solve();
    EXPECT_EQ(r.status, SolveStatus::InvalidInput) << what;
    EXPECT_TRUE(solver.solution().allFinite()) << what;
    EXPECT_TRUE(bitwiseEqual(solver.solution(), good)) << what;
    ASSERT_TRUE(solver.setProblem(qp));  // a valid problem clears the error
    EXPECT_STREQ(solver.inputError(), "");
  };
  Vector q_nan = qp.q;
  q_nan[2] = std::numeric_limits<double>::quiet_NaN();
  expectRejected(solver.setVectors(q_nan, qp.l, qp.u), "NaN in q");
  Vector l_nan = qp.l;
  l_nan[1] = std::numeric_limits<double>::quiet_NaN();
  expectRejected(solver.setVectors(qp.q, l_nan, qp.u), "NaN in l");
  Vector l_above = qp.l;
  l_above[0] = qp.u[0] + 1.0;
  expectRejected(solver.setVectors(qp.q, l_above, qp.u), "l > u");
  Vector q_inf = qp.q;
  q_inf[0] = kInf;
  expectRejected(solver.setVectors(q_inf, qp.l, qp.u), "infinite q");
  Matrix a_inf = qp.A;
  a_inf(0, 0) = kInf;
  expectRejected(solver.setMatrices(qp.P, a_inf), "infinite A");
  Matrix p_asym = qp.P;
  p_asym(0, 1) += 1.0;
  expectRejected(solver.setMatrices(p_asym, qp.A), "asymmetric P");
  expectRejected(solver.setMatrices(Matrix::Identity(5, 5), qp.A), "wrong size");
}

TEST(AdmmSolver, ReportsANonConvexProblem) {
  DenseQp qp;
  qp.P = Matrix::Identity(2, 2);
  qp.P(0, 0) = -1.0;
  qp.q = Vector::Zero(2);
  qp.A = Matrix::Identity(2, 2);
  qp.l = Vector::Constant(2, -1.0);
  qp.u = Vector::Constant(2, 1.0);
  AdmmSolver solver(2, 2);
  ASSERT_TRUE(solver.setProblem(qp));
  EXPECT_EQ(solver.solve().status, SolveStatus::NonConvex);
  EXPECT_TRUE(solver.solution().allFinite());
}

TEST(AdmmSolver, StopsAtTheIterationLimit) {
  Rng rng(26);
  const DenseQp qp = randomFeasibleQp(rng, 20, 30, 20, 1.0);
  AdmmSettings settings = tightSettings();
  settings.max_iterations = 7;
  settings.check_interval = 5;
  settings.adaptive_rho_interval = 5;
  AdmmSolver solver(20, qp.numConstraints(), settings);
  ASSERT_TRUE(solver.setProblem(qp));
  const SolveResult r = solver.solve();
  EXPECT_EQ(r.status, SolveStatus::MaxIterations);
  EXPECT_EQ(r.iterations, 7);
  EXPECT_TRUE(solver.solution().allFinite());
}

TEST(AdmmSolver, PolishReachesHighAccuracyWithLooseAdmmTolerances) {
  Rng rng(27);
  AdmmSettings settings;  // the loose default tolerances 1e-3
  settings.polish = true;
  int polished = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const DenseQp qp = randomFeasibleQp(rng, 12, 18, 12, 0.7);
    AdmmSolver solver(12, qp.numConstraints(), settings);
    ASSERT_TRUE(solver.setProblem(qp));
    const SolveResult r = solver.solve();
    ASSERT_EQ(r.status, SolveStatus::Solved);
    if (!r.polished) continue;
    ++polished;
    EXPECT_LT(qp.constraintViolation(solver.solution()), 1e-9);
    EXPECT_LT(r.dual_residual, 1e-8);
  }
  EXPECT_GE(polished, 15);
}

TEST(AdmmSettings, ValidatesTheConfiguration) {
  const auto node =
      ConfigNode::fromString("rho: 0.2\ncheck_interval: 10\nadaptive_rho_interval: 30\n", "control.yaml");
  const AdmmSettings s = AdmmSettings::fromYaml(node);
  EXPECT_DOUBLE_EQ(s.rho, 0.2);
  EXPECT_EQ(s.adaptive_rho_interval, 30);

  const auto not_multiple =
      ConfigNode::fromString("check_interval: 10\nadaptive_rho_interval: 25\n", "control.yaml");
  try {
    AdmmSettings::fromYaml(not_multiple);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("adaptive_rho_interval"), std::string::npos) << e.what();
  }
  EXPECT_THROW(AdmmSettings::fromYaml(ConfigNode::fromString("alpha: 2.5\n", "control.yaml")), ConfigError);
  EXPECT_THROW(AdmmSettings::fromYaml(ConfigNode::fromString("rho: 10\nrho_max: 1\n", "control.yaml")),
               ConfigError);
  AdmmSettings bad;
  bad.sigma = 0.0;
  EXPECT_THROW(AdmmSolver(2, 1, bad), std::invalid_argument);
}

}  // namespace
}  // namespace slopenav::qp
