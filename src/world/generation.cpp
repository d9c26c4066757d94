#include "generation.hpp"

#include <algorithm>
#include <cmath>

#include "slopenav/world/distance.hpp"

namespace slopenav::world::detail {

RouteClearance::RouteClearance(const std::vector<Vec3>& route, const std::optional<Vec3>& takeoff_point) {
  // The take-off column reaches far below any terrain, so that it meets the ground wherever it is.
  constexpr double kColumnDepth = 1000.0;
  if (takeoff_point) {
    Leg column{*takeoff_point - Vec3(0.0, 0.0, kColumnDepth), *takeoff_point, {}};
    column.box.add(column.a);
    column.box.add(column.b);
    legs_.push_back(column);
  }
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    Leg leg{route[i], route[i + 1], {}};
    leg.box.add(leg.a);
    leg.box.add(leg.b);
    legs_.push_back(leg);
  }
  if (route.size() == 1) {
    Leg leg{route[0], route[0], {}};
    leg.box.add(route[0]);
    legs_.push_back(leg);
  }
}

double RouteClearance::distance(const Vec3& a, const Vec3& b, double limit) const {
  double best = std::numeric_limits<double>::infinity();
  const Vec3 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  for (const Leg& leg : legs_) {
    const double reach = std::min(best, limit);
    // Boxes farther apart than `reach` cannot hold a closer pair of points.
    if ((lo.array() > leg.box.max.array() + reach).any() || (hi.array() < leg.box.min.array() - reach).any())
      continue;
    best = std::min(best, segmentDistance(a, b, leg.a, leg.b));
  }
  return best;
}

bool KeepOut::blocks(const Vec2& p, double radius) const {
  for (const Zone& z : zones_) {
    const Vec3 a(z.a.x(), z.a.y(), 0.0), b(z.b.x(), z.b.y(), 0.0), q(p.x(), p.y(), 0.0);
    const double s = closestParameterOnSegment(q, a, b);
    if ((q - (a + s * (b - a))).norm() < z.radius + radius) return true;
  }
  return false;
}

void appendQuad(TriangleMesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Vec3* p : {&a, &b, &c, &d}) mesh.vertices.push_back(p->cast<float>());
  mesh.triangles.push_back({base, base + 1, base + 2});
  mesh.triangles.push_back({base, base + 2, base + 3});
}

void appendBox(TriangleMesh& mesh, const Vec3& center, const Vec3& half_size, double yaw) {
  const Mat3 r = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) ? half_size.x() : -half_size.x(), (k & 2) ? half_size.y() : -half_size.y(),
                      (k & 4) ? half_size.z() : -half_size.z());
    mesh.vertices.push_back((center + r * corner).cast<float>());
  }
  // Two triangles per face, wound outward.
  constexpr std::uint32_t faces[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                                          {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  for (const auto& f : faces) mesh.triangles.push_back({base + f[0], base + f[1], base + f[2]});
}

Curve rod(ObjectKind kind, double reflectivity, const Vec3& a, const Vec3& b, double radius) {
  Curve c;
  c.kind = kind;
  c.reflectivity = static_cast<float>(reflectivity);
  c.points = {{a.cast<float>(), static_cast<float>(radius)}, {b.cast<float>(), static_cast<float>(radius)}};
  return c;
}

Vec3 randomUnitVector(Rng& rng) {
  // Uniform on the sphere: uniform z and azimuth.
  const double z = rng.uniform(-1.0, 1.0);
  const double az = rng.uniform(0.0, 2.0 * kPi);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(az), r * std::sin(az), z};
}

Vec3 randomInUnitBall(Rng& rng) { return randomUnitVector(rng) * std::cbrt(rng.uniform()); }

Vec3 lift(const Vec2& xy, double z) { return {xy.x(), xy.y(), z}; }

}  // namespace slopenav::world::detail
