#include "slopenav/planning/segment_ellipsoid.hpp"

#include <algorithm>
#include <cmath>

namespace slopenav::planning {

double Ellipsoid::metric(const Vec3& p) const {
  return (frame.transpose() * (p - center)).cwiseQuotient(semi_axes).norm();
}

Vec3 Ellipsoid::outwardNormal(const Vec3& p) const {
  // Gradient of the squared metric: frame * diag(1 / axes^2) * frame^T * (p - center).
  const Vec3 local = (frame.transpose() * (p - center)).cwiseQuotient(semi_axes.cwiseProduct(semi_axes));
  return (frame * local).normalized();
}

namespace {

/// A unit vector perpendicular to `axis`, chosen deterministically (horizontal when possible).
Vec3 perpendicularTo(const Vec3& axis) {
  const Vec3 horizontal = Vec3::UnitZ().cross(axis);
  if (horizontal.norm() > 1e-6) return horizontal.normalized();
  return Vec3::UnitY().cross(axis).normalized();
}

}  // namespace

Ellipsoid fitSegmentEllipsoid(const Vec3& a, const Vec3& b, std::span<const Vec3> points) {
  Ellipsoid e;
  e.center = 0.5 * (a + b);
  const double length = (b - a).norm();
  const Vec3 x_axis = length > 2.0 * kMinSemiAxis ? Vec3((b - a) / length) : Vec3::UnitX();
  const double semi_a = std::max(0.5 * length, kMinSemiAxis);

  // Second axis, on the body of revolution about the segment: a point at axial offset x and
  // radial distance r is on the surface when b = r / sqrt(1 - x^2 / a^2).
  double semi_b = semi_a;
  Vec3 limiting_radial = Vec3::Zero();
  for (const Vec3& p : points) {
    const Vec3 u = p - e.center;
    const double x = u.dot(x_axis);
    const double k = 1.0 - (x / semi_a) * (x / semi_a);
    if (k <= 0.0) continue;  // beyond the ends: never inside
    const Vec3 radial = u - x * x_axis;
    const double candidate = radial.norm() / std::sqrt(k);
    if (candidate < semi_b) {
      semi_b = candidate;
      limiting_radial = radial;
    }
  }
  semi_b = std::max(semi_b, kMinSemiAxis);

  // Roll the frame so that the second axis points at the limiting point.
  const Vec3 y_axis =
      limiting_radial.norm() > kMinSemiAxis ? Vec3(limiting_radial.normalized()) : perpendicularTo(x_axis);
  const Vec3 z_axis = x_axis.cross(y_axis);

  // Third axis, restarting from the ball's radius: on the surface when
  // c = |z| / sqrt(1 - x^2 / a^2 - y^2 / b^2).
  double semi_c = semi_a;
  for (const Vec3& p : points) {
    const Vec3 u = p - e.center;
    const double x = u.dot(x_axis) / semi_a, y = u.dot(y_axis) / semi_b;
    const double k = 1.0 - x * x - y * y;
    if (k <= 1e-12) continue;  // on or outside the body of revolution (the limiting point itself)
    semi_c = std::min(semi_c, std::fabs(u.dot(z_axis)) / std::sqrt(k));
  }
  // Every point satisfies x^2/a^2 + (y^2 + z^2)/b^2 >= 1, so each candidate is >= b; the clamp
  // only removes rounding (the limiting point itself has z ~ 0 and k ~ 0).
  semi_c = std::max(semi_c, semi_b);

  e.frame.col(0) = x_axis;
  e.frame.col(1) = y_axis;
  e.frame.col(2) = z_axis;
  e.semi_axes = Vec3(semi_a, semi_b, semi_c);
  return e;
}

}  // namespace slopenav::planning
