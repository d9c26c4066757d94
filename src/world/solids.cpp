#include "slopenav/world/solids.hpp"

#include <cmath>

namespace slopenav::world {

bool isClosedSolid(ObjectKind kind) {
  return kind == ObjectKind::Box || kind == ObjectKind::Stone || kind == ObjectKind::Stairs;
}

bool insideClosedMesh(const TriangleMesh& mesh, const Vec3& p) {
  double solid_angle = 0.0;
  for (const auto& t : mesh.triangles) {
    // Van Oosterom and Strackee: tan(omega / 2) of the triangle seen from p.
    const Vec3 a = mesh.vertices[t[0]].cast<double>() - p;
    const Vec3 b = mesh.vertices[t[1]].cast<double>() - p;
    const Vec3 c = mesh.vertices[t[2]].cast<double>() - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    solid_angle += 2.0 * std::atan2(numerator, denominator);
  }
  return std::abs(solid_angle) > 2.0 * kPi;  // a winding number above 1/2
}

std::optional<std::uint32_t> solidContaining(const World& world, const Vec3& p) {
  for (std::size_t i = 0; i < world.meshes.size(); ++i) {
    const TriangleMesh& mesh = world.meshes[i];
    if (!isClosedSolid(mesh.kind) || !boundsOf(mesh).contains(p)) continue;
    if (insideClosedMesh(mesh, p)) return static_cast<std::uint32_t>(i);
  }
  return std::nullopt;
}

}  // namespace slopenav::world
