#include <gtest/gtest.h>

#include "slopenav/common/rng.hpp"
#include "slopenav/eval/metrics.hpp"

using namespace slopenav;
using namespace slopenav::eval;

namespace {

std::vector<StampedPose> helix(std::size_t n) {
  std::vector<StampedPose> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = 0.05 * static_cast<double>(i);
    out.push_back({static_cast<TimeNs>(i) * 5'000'000,
                   {Vec3(3 * std::cos(s), 3 * std::sin(s), 0.2 * s), yawRotation(s)}});
  }
  return out;
}

}  // namespace

TEST(Metrics, AlignmentRecoversARigidTransformAndAteIsThenZero) {
  const auto truth = helix(400);
  const Pose offset{Vec3(10, -4, 2), Quat(Eigen::AngleAxisd(0.7, Vec3(0.2, 0.1, 1).normalized()))};
  std::vector<StampedPose> estimate;
  for (const auto& p : truth) estimate.push_back({p.stamp, offset.inverse().compose(p.pose)});
  const Pose aligned = alignTrajectories(truth, estimate, 0, truth.size());
  EXPECT_LT((aligned.position - offset.position).norm(), 1e-9);
  EXPECT_LT(aligned.orientation.angularDistance(offset.orientation), 1e-9);
  const TrajectoryError e = trajectoryError(truth, estimate);
  EXPECT_LT(e.ate_rmse_m, 1e-9);
  EXPECT_LT(e.drift_percent, 1e-7);
}

TEST(Metrics, AteIsTheRmsOfTheResidualNoise) {
  const auto truth = helix(4000);
  Rng rng(3);
  std::vector<StampedPose> estimate = truth;
  for (auto& p : estimate)
    p.pose.position += Vec3(rng.normal(0, 0.01), rng.normal(0, 0.01), rng.normal(0, 0.01));
  // Isotropic 1 cm noise per axis: RMS of the 3-D error is sqrt(3) cm.
  EXPECT_NEAR(trajectoryError(truth, estimate).ate_rmse_m, std::sqrt(3.0) * 0.01, 0.001);
}

TEST(Metrics, StickFollowingAndStuckTime) {
  std::vector<SeriesSample> series(10);
  for (auto& s : series) {
    s.stick_velocity = Vec3(1, 0, 0);
    s.velocity = Vec3(0.8, 0.1, 0);
    s.d_min = 5.0;
    s.commanded_direction_clear = true;
  }
  series[0].cause = nav::FallbackCause::CorridorFailure;  // not counted: constrained
  series[1].d_min = 0.5;                                  // not counted: near an obstacle
  series[2].velocity = Vec3::Zero();                      // stuck against a clear corridor
  series[3].velocity = Vec3::Zero();                      // hovering, the stick's way blocked
  series[3].commanded_direction_clear = false;
  const StickFollowing f = stickFollowing(series, 1.3);
  EXPECT_EQ(f.samples, 8u);
  EXPECT_NEAR(f.median_speed_ratio, 0.8, 1e-12);
  EXPECT_NEAR(timeHoveringAgainstStick(series, 0.1, HoverAgainstStick::ClearCorridorOnly), 0.1, 1e-12);
  EXPECT_NEAR(timeHoveringAgainstStick(series, 0.1, HoverAgainstStick::Any), 0.2, 1e-12);
}
