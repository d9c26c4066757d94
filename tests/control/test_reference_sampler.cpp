#include <gtest/gtest.h>

#include <vector>

#include "control_fixtures.hpp"
#include "slopenav/control/reference_sampler.hpp"

namespace slopenav::control {
namespace {

using testing::boxCorridor;

const msgs::Corridor kLargeBox = boxCorridor(Vec3::Constant(-100.0), Vec3::Constant(100.0));

TEST(ReferenceSampler, StartsAtTheClosestPointAndKeepsTheSpacing) {
  const std::vector<Vec3> path = {Vec3(0, 0, 1), Vec3(10, 0, 1)};
  std::vector<Vec3> out(15);
  const ReferenceSampling s = sampleReferences(path, kLargeBox, Vec3(2.3, 0.7, 0.4), 0.2, out);
  EXPECT_EQ(s.stop, ReferenceSampling::Stop::HorizonFilled);
  EXPECT_EQ(s.valid, 15);
  EXPECT_LT((out[0] - Vec3(2.3, 0, 1)).norm(), 1e-12);  // the projection of the drone onto P
  for (std::size_t n = 1; n < out.size(); ++n) EXPECT_NEAR((out[n] - out[n - 1]).norm(), 0.2, 1e-12);
}

TEST(ReferenceSampler, SpacingIsArcLengthAcrossCorners) {
  // An L-shaped path: samples follow the polyline, so the straight-line distance across the
  // corner is shorter than the spacing but the arc length is exact.
  const std::vector<Vec3> path = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 5, 0)};
  std::vector<Vec3> out(10);
  sampleReferences(path, kLargeBox, Vec3(0, 0, 0), 0.3, out);
  for (std::size_t n = 0; n < out.size(); ++n) {
    const double s = 0.3 * static_cast<double>(n);
    const Vec3 expected = s <= 1.0 ? Vec3(s, 0, 0) : Vec3(1, s - 1.0, 0);
    EXPECT_LT((out[n] - expected).norm(), 1e-12) << "sample " << n;
  }
}

TEST(ReferenceSampler, StopsAtThePathEndAndPads) {
  const std::vector<Vec3> path = {Vec3(0, 0, 0), Vec3(1.0, 0, 0)};
  std::vector<Vec3> out(15);
  const ReferenceSampling s = sampleReferences(path, kLargeBox, Vec3(0, 0, 0), 0.3, out);
  EXPECT_EQ(s.stop, ReferenceSampling::Stop::PathEnd);
  // 0, 0.3, 0.6, 0.9, then the end point 1.0 (the walk stops at the end).
  EXPECT_EQ(s.valid, 5);
  EXPECT_LT((out[3] - Vec3(0.9, 0, 0)).norm(), 1e-12);
  for (std::size_t n = 4; n < out.size(); ++n) EXPECT_LT((out[n] - Vec3(1.0, 0, 0)).norm(), 1e-12) << n;
}

TEST(ReferenceSampler, StopsWhereASampleLeavesTheCorridor) {
  const std::vector<Vec3> path = {Vec3(0, 0, 0), Vec3(10, 0, 0)};
  const msgs::Corridor corridor = boxCorridor(Vec3(-1, -1, -1), Vec3(1.05, 1, 1));
  std::vector<Vec3> out(15);
  const ReferenceSampling s = sampleReferences(path, corridor, Vec3(0, 0, 0), 0.25, out);
  EXPECT_EQ(s.stop, ReferenceSampling::Stop::CorridorBorder);
  EXPECT_EQ(s.valid, 5);  // 0, 0.25, 0.5, 0.75, 1.0; 1.25 is outside
  for (std::size_t n = 4; n < out.size(); ++n) EXPECT_LT((out[n] - Vec3(1.0, 0, 0)).norm(), 1e-12) << n;
}

TEST(ReferenceSampler, KeepsAnEscapeThatStartsOutsideTheCorridor) {
  // The drone is in an inflated zone outside the corridor; P_inf leads into it.
  const std::vector<Vec3> path = {Vec3(-1, 0, 0), Vec3(0, 0, 0), Vec3(3, 0, 0)};
  const msgs::Corridor corridor = boxCorridor(Vec3(-0.1, -1, -1), Vec3(1.0, 1, 1));
  std::vector<Vec3> out(15);
  const ReferenceSampling s = sampleReferences(path, corridor, Vec3(-1, 0, 0), 0.4, out);
  EXPECT_EQ(s.stop, ReferenceSampling::Stop::CorridorBorder);
  // -1, -0.6, -0.2 (outside, kept), 0.2, 0.6, 1.0 (inside), 1.4 leaves.
  EXPECT_EQ(s.valid, 6);
  EXPECT_LT((out[0] - Vec3(-1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((out[14] - Vec3(1.0, 0, 0)).norm(), 1e-12);
}

TEST(ReferenceSampler, ZeroSpeedHoldsTheClosestPoint) {
  const std::vector<Vec3> path = {Vec3(0, 0, 0), Vec3(4, 0, 0)};
  std::vector<Vec3> out(15);
  const ReferenceSampling s = sampleReferences(path, kLargeBox, Vec3(1, 1, 0), 0.0, out);
  for (const Vec3& p : out) EXPECT_LT((p - Vec3(1, 0, 0)).norm(), 1e-12);
  EXPECT_EQ(s.valid, 15);
}

TEST(ReferenceSampler, SinglePointPath) {
  std::vector<Vec3> out(5);
  const ReferenceSampling s = sampleReferences({Vec3(1, 2, 3)}, kLargeBox, Vec3::Zero(), 0.5, out);
  EXPECT_EQ(s.stop, ReferenceSampling::Stop::PathEnd);
  EXPECT_EQ(s.valid, 1);
  for (const Vec3& p : out) EXPECT_EQ(p, Vec3(1, 2, 3));
}

}  // namespace
}  // namespace slopenav::control
