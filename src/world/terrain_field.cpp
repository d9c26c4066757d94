#include <algorithm>
#include <cmath>

#include "slopenav/common/rng.hpp"
#include "slopenav/world/world_generator.hpp"

namespace slopenav::world {

namespace {

// Value noise in [-1, 1]: random values on an integer lattice, blended with smoothstep.
double valueNoise(std::uint64_t seed, double x, double y) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
  auto lattice = [&](std::int64_t i, std::int64_t j) {
    return 2.0 * unitFromHash(hashOf(seed, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j))) -
           1.0;
  };
  auto smooth = [](double u) { return u * u * (3.0 - 2.0 * u); };
  const double u = smooth(x - fx), v = smooth(y - fy);
  const double a = lattice(ix, iy) + u * (lattice(ix + 1, iy) - lattice(ix, iy));
  const double b = lattice(ix, iy + 1) + u * (lattice(ix + 1, iy + 1) - lattice(ix, iy + 1));
  return a + v * (b - a);
}

}  // namespace

TerrainField::TerrainField(const TerrainSpec& spec, std::uint64_t seed)
    : spec_(spec),
      seed_(hashOf(seed, 0x7E44A1Dull)),
      uphill_(std::cos(spec.rise_direction), std::sin(spec.rise_direction)) {
  const Vec2 extent = spec_.max_xy - spec_.min_xy;
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / spec_.cell_m)));
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / spec_.cell_m)));
  dx_ = extent.x() / nx_;
  dy_ = extent.y() / ny_;
  heights_.resize(static_cast<std::size_t>(nx_ + 1) * static_cast<std::size_t>(ny_ + 1));
  for (int j = 0; j <= ny_; ++j) {
    for (int i = 0; i <= nx_; ++i) {
      heights_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_ + 1) +
               static_cast<std::size_t>(i)] =
          static_cast<float>(surface(spec_.min_xy.x() + i * dx_, spec_.min_xy.y() + j * dy_));
    }
  }
}

double TerrainField::surface(double x, double y) const {
  const double plane = std::tan(spec_.inclination) * (x * uphill_.x() + y * uphill_.y());
  // Two octaves, scaled so that the bumps stay within +-roughness.
  const double w = spec_.roughness_wavelength_m;
  const double bumps =
      (valueNoise(seed_, x / w, y / w) + 0.5 * valueNoise(seed_ + 1, 2.3 * x / w, 2.3 * y / w)) / 1.5;
  return plane + spec_.roughness_m * bumps;
}

bool TerrainField::contains(const Vec2& xy) const {
  return (xy.array() >= spec_.min_xy.array()).all() && (xy.array() <= spec_.max_xy.array()).all();
}

double TerrainField::height(double x, double y) const {
  const double gx = std::clamp((x - spec_.min_xy.x()) / dx_, 0.0, static_cast<double>(nx_));
  const double gy = std::clamp((y - spec_.min_xy.y()) / dy_, 0.0, static_cast<double>(ny_));
  const int i = std::min(static_cast<int>(gx), nx_ - 1);
  const int j = std::min(static_cast<int>(gy), ny_ - 1);
  const double fx = gx - i, fy = gy - j;
  auto h = [&](int di, int dj) {
    return static_cast<double>(heights_[static_cast<std::size_t>(j + dj) * static_cast<std::size_t>(nx_ + 1) +
                                        static_cast<std::size_t>(i + di)]);
  };
  // Each cell is split along its (0, 0)-(1, 1) diagonal, as in mesh().
  if (fx >= fy) return h(0, 0) + fx * (h(1, 0) - h(0, 0)) + fy * (h(1, 1) - h(1, 0));
  return h(0, 0) + fy * (h(0, 1) - h(0, 0)) + fx * (h(1, 1) - h(0, 1));
}

TriangleMesh TerrainField::mesh() const {
  TriangleMesh m;
  m.kind = ObjectKind::Terrain;
  m.reflectivity = static_cast<float>(spec_.reflectivity);
  m.vertices.reserve(heights_.size());
  for (int j = 0; j <= ny_; ++j) {
    for (int i = 0; i <= nx_; ++i) {
      m.vertices.emplace_back(static_cast<float>(spec_.min_xy.x() + i * dx_),
                              static_cast<float>(spec_.min_xy.y() + j * dy_),
                              heights_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_ + 1) +
                                       static_cast<std::size_t>(i)]);
    }
  }
  auto index = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nx_ + 1) + i); };
  m.triangles.reserve(static_cast<std::size_t>(2 * nx_ * ny_));
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      m.triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
      m.triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  }
  return m;
}

}  // namespace slopenav::world
