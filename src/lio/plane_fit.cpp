#include "slopenav/lio/plane_fit.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace slopenav::lio {

namespace {
// Variance (m^2) the second direction of spread must exceed for the points to span a plane:
// points within ~1 mm of a line do not define one.
constexpr double kMinInPlaneVariance = 1e-6;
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
  if (eigen.eigenvalues()(1) < kMinInPlaneVariance) return std::nullopt;
  Plane plane;
  plane.normal = eigen.eigenvectors().col(0).normalized();
  plane.offset = -plane.normal.dot(centroid);
  for (int i = 0; i < count; ++i) {
    if (std::fabs(plane.signedDistance(points[i].cast<double>())) > max_distance) return std::nullopt;
  }
  return plane;
}

}  // namespace slopenav::lio
