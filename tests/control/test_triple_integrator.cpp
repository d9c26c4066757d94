#include <gtest/gtest.h>

#include "slopenav/common/rng.hpp"
#include "slopenav/control/triple_integrator.hpp"

namespace slopenav::control {
namespace {

TEST(TripleIntegrator, AdvanceIsTheExactConstantJerkMotion) {
  const KinematicState s{Vec3(1, 2, 3), Vec3(0.5, -1, 0), Vec3(0, 2, -1)};
  const Vec3 j(3, 0, -6);
  const double t = 0.37;
  const KinematicState n = advance(s, j, t);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(
        n.position[axis],
        s.position[axis] + s.velocity[axis] * t + s.acceleration[axis] * t * t / 2 + j[axis] * t * t * t / 6,
        1e-14);
    EXPECT_NEAR(n.velocity[axis], s.velocity[axis] + s.acceleration[axis] * t + j[axis] * t * t / 2, 1e-14);
    EXPECT_NEAR(n.acceleration[axis], s.acceleration[axis] + j[axis] * t, 1e-14);
  }
  // Ten short steps make one long step (the model is exact, not an approximation).
  KinematicState stepped = s;
  for (int k = 0; k < 10; ++k) stepped = advance(stepped, j, t / 10);
  EXPECT_LT((stepped.position - n.position).norm(), 1e-12);
}

TEST(TripleIntegrator, CondensedMatricesMatchAStepByStepRollout) {
  const int N = 15;
  const double dt = 0.1;
  const CondensedModel model(N, dt);
  Rng rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d s0(rng.normal(), rng.normal(), rng.normal());
    Eigen::VectorXd u(N);
    for (int k = 0; k < N; ++k) u[k] = 30.0 * rng.normal();
    const Eigen::VectorXd p = model.positionFromState() * s0 + model.positionFromInputs() * u;
    const Eigen::VectorXd v = model.velocityFromState() * s0 + model.velocityFromInputs() * u;
    const Eigen::VectorXd a = model.accelerationFromState() * s0 + model.accelerationFromInputs() * u;
    double pp = s0[0], vv = s0[1], aa = s0[2];
    for (int n = 1; n <= N; ++n) {
      advanceAxis(pp, vv, aa, u[n - 1], dt);
      EXPECT_NEAR(p[n - 1], pp, 1e-10);
      EXPECT_NEAR(v[n - 1], vv, 1e-10);
      EXPECT_NEAR(a[n - 1], aa, 1e-10);
    }
  }
  // A step's inputs never reach back in time.
  EXPECT_EQ(
      model.positionFromInputs().triangularView<Eigen::StrictlyUpper>().toDenseMatrix().cwiseAbs().maxCoeff(),
      0.0);
}

}  // namespace
}  // namespace slopenav::control
