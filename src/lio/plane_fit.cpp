#include "slopenav/lio/plane_fit.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace slopenav::lio {

namespace {
// The points span a plane only when their second direction of spread is a fair share of the
// first: a strip of points along one scan line (a distant ground patch seen by one line, a
// wire) fixes only the line, and the normal found around it would be set by range noise. Such a
// "plane" pulls the estimate sideways along an unobserved direction (measured over flat ground
// with one box in view: the first update put 6.4 m/s into the hover's velocity with the 1 mm
// test this replaces, 1.1 m/s with this one; that view stays degenerate and is reported so).
constexpr double kMinSpreadRatio = 0.1;              // second over first standard deviation
constexpr double kMinInPlaneVariance = 0.01 * 0.01;  // m^2: at least 1 cm across
}  // namespace

std::optional<Plane> fitPlane(const Vec3f* points, int count, double max_distance) {
  if (count < 3) return std::nullopt;
  Vec3 centroid = Vec3::Zero();
  for (int i = 0; i < count; ++i) centroid += points[i].cast<double>();
  centroid /= count;
  Mat3 scatter = Mat3::Zero();
  for (int i = 0; i < count; ++i) {
    const Vec3 d = points[i].cast<double>() - centroid;
    scatter.noalias() += d * d.transpose();
  }
  scatter /= count;
  Eigen::SelfAdjointEigenSolver<Mat3> eigen;
  eigen.computeDirect(scatter);
  const Vec3 variances = eigen.eigenvalues();  // ascending
  if (variances(1) < kMinInPlaneVariance || variances(1) < kMinSpreadRatio * kMinSpreadRatio * variances(2)) {
    return std::nullopt;
  }
  Plane plane;
  plane.normal = eigen.eigenvectors().col(0).normalized();
  plane.offset = -plane.normal.dot(centroid);
  for (int i = 0; i < count; ++i) {
    if (std::fabs(plane.signedDistance(points[i].cast<double>())) > max_distance) return std::nullopt;
  }
  return plane;
}

}  // namespace slopenav::lio
