#include "slopenav/world/geometry.hpp"

#include <string_view>

#include "slopenav/world/world.hpp"

namespace slopenav::world {

namespace {

constexpr std::string_view kKindNames[kObjectKindCount] = {
    "terrain", "trunk",        "branch", "foliage", "vine",   "post",   "wire_rope",
    "net",     "scaffold_rod", "box",    "stone",   "stairs", "person",
};

}  // namespace

std::string_view toString(ObjectKind kind) {
  const auto i = static_cast<std::size_t>(kind);
  return i < static_cast<std::size_t>(kObjectKindCount) ? kKindNames[i] : std::string_view("unknown");
}

std::optional<ObjectKind> objectKindFromString(std::string_view name) {
  for (int i = 0; i < kObjectKindCount; ++i) {
    if (kKindNames[i] == name) return static_cast<ObjectKind>(i);
  }
  return std::nullopt;
}

Aabb boundsOf(const TriangleMesh& mesh) {
  Aabb box;
  for (const Vec3f& v : mesh.vertices) box.add(v.cast<double>());
  return box;
}

Aabb boundsOf(const Curve& curve) {
  Aabb box;
  for (const CurvePoint& p : curve.points) {
    const Vec3 c = p.position.cast<double>();
    box.add(c - Vec3::Constant(p.radius));
    box.add(c + Vec3::Constant(p.radius));
  }
  return box;
}

std::size_t World::triangleCount() const {
  std::size_t n = 0;
  for (const auto& m : meshes) n += m.triangles.size();
  return n;
}

std::size_t World::curveSegmentCount() const {
  std::size_t n = 0;
  for (const auto& c : curves) n += c.points.size() >= 2 ? c.points.size() - 1 : 0;
  return n;
}

void World::updateBounds() {
  bounds = Aabb{};
  for (const auto& m : meshes) bounds.add(boundsOf(m));
  for (const auto& c : curves) bounds.add(boundsOf(c));
}

}  // namespace slopenav::world
