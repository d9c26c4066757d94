#include "slopenav/world/ply.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace slopenav::world {

namespace {

static_assert(std::endian::native == std::endian::little, "the PLY writer assumes a little-endian host");

constexpr int kTubeSides = 6;

struct PlyBuilder {
  std::vector<Vec3f> vertices;
  struct Face {
    std::uint32_t v[3];
    std::array<std::uint8_t, 3> color;
  };
  std::vector<Face> faces;

  void addMesh(const TriangleMesh& m) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    vertices.insert(vertices.end(), m.vertices.begin(), m.vertices.end());
    const auto color = colorOf(m.kind);
    for (const auto& t : m.triangles) faces.push_back({{base + t[0], base + t[1], base + t[2]}, color});
  }

  void addTube(const Vec3& a, double ra, const Vec3& b, double rb, ObjectKind kind) {
    const Vec3 axis = b - a;
    if (axis.norm() < 1e-9) {
      addSphere(a, std::max(ra, rb), kind);
      return;
    }
    const Vec3 w = axis.normalized();
    const Vec3 u = w.cross(std::fabs(w.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX()).normalized();
    const Vec3 v = w.cross(u);
    const auto base = static_cast<std::uint32_t>(vertices.size());
    for (int end = 0; end < 2; ++end) {
      const Vec3& c = end == 0 ? a : b;
      const double r = end == 0 ? ra : rb;
      for (int k = 0; k < kTubeSides; ++k) {
        const double th = 2.0 * kPi * k / kTubeSides;
        vertices.push_back((c + r * (std::cos(th) * u + std::sin(th) * v)).cast<float>());
      }
    }
    const auto color = colorOf(kind);
    for (std::uint32_t k = 0; k < kTubeSides; ++k) {
      const std::uint32_t k1 = (k + 1) % kTubeSides;
      faces.push_back({{base + k, base + k1, base + kTubeSides + k1}, color});
      faces.push_back({{base + k, base + kTubeSides + k1, base + kTubeSides + k}, color});
    }
  }

  void addSphere(const Vec3& c, double r, ObjectKind kind) {
    // An octahedron is enough to show a head or a joint.
    const auto base = static_cast<std::uint32_t>(vertices.size());
    constexpr double kDirections[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                          {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    for (const auto& d : kDirections) vertices.push_back((c + r * Vec3(d[0], d[1], d[2])).cast<float>());
    const auto color = colorOf(kind);
    constexpr std::uint32_t tris[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                          {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    for (const auto& t : tris) faces.push_back({{base + t[0], base + t[1], base + t[2]}, color});
  }
};

}  // namespace

std::array<std::uint8_t, 3> colorOf(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::Terrain:
      return {150, 120, 85};
    case ObjectKind::Trunk:
      return {95, 65, 40};
    case ObjectKind::Branch:
      return {130, 95, 60};
    case ObjectKind::Foliage:
      return {60, 150, 55};
    case ObjectKind::Vine:
      return {110, 170, 60};
    case ObjectKind::Post:
      return {70, 70, 80};
    case ObjectKind::WireRope:
      return {200, 200, 210};
    case ObjectKind::Net:
      return {40, 200, 200};
    case ObjectKind::ScaffoldRod:
      return {240, 150, 30};
    case ObjectKind::Box:
      return {200, 170, 120};
    case ObjectKind::Stone:
      return {130, 130, 130};
    case ObjectKind::Stairs:
      return {180, 180, 170};
    case ObjectKind::Person:
      return {220, 40, 40};
  }
  return {255, 0, 255};
}

void writePly(const World& world, const std::filesystem::path& file, TimeNs actors_at) {
  PlyBuilder ply;
  for (const auto& m : world.meshes) ply.addMesh(m);
  for (const auto& c : world.curves) {
    for (std::size_t i = 0; i + 1 < c.points.size(); ++i) {
      ply.addTube(c.points[i].position.cast<double>(), c.points[i].radius,
                  c.points[i + 1].position.cast<double>(), c.points[i + 1].radius, c.kind);
    }
  }
  for (const auto& a : world.actors) {
    const ActorShape shape = shapeAt(a, actors_at);
    for (int i = 0; i < shape.capsule_count; ++i) {
      const Capsule& c = shape.capsules[static_cast<std::size_t>(i)];
      ply.addTube(c.a, c.radius, c.b, c.radius, shape.kind);
    }
  }
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("writePly: cannot open " + file.string());
  out << "ply\nformat binary_little_endian 1.0\ncomment slopenav world\n"
      << "element vertex " << ply.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face " << ply.faces.size()
      << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar "
         "blue\n"
      << "end_header\n";
  for (const Vec3f& v : ply.vertices) {
    const float xyz[3] = {v.x(), v.y(), v.z()};
    out.write(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  }
  for (const auto& f : ply.faces) {
    char record[16];
    record[0] = 3;
    for (int k = 0; k < 3; ++k) {
      const auto index = static_cast<std::int32_t>(f.v[k]);
      std::memcpy(record + 1 + 4 * k, &index, 4);
    }
    std::memcpy(record + 13, f.color.data(), 3);
    out.write(record, sizeof(record));
  }
  if (!out) throw std::runtime_error("writePly: failed writing " + file.string());
}

}  // namespace slopenav::world
