// Man-made structures of a slope (debris-resisting barriers, nets, scaffolds, boxes,
// maintenance-access stairs) and landslide stones.

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "generation.hpp"

namespace slopenav::world::detail {

namespace {

void requireOnTerrain(const GenerationContext& ctx, const Vec2& xy, const std::string& what) {
  if (!ctx.terrain.contains(xy)) {
    throw std::invalid_argument("world: " + what + " at (" + std::to_string(xy.x()) + ", " +
                                std::to_string(xy.y()) + ") lies outside the terrain");
  }
}

/// A straight run over the ground between two points of the terrain.
struct Span {
  Vec2 from;
  Vec2 dir;  // unit
  double length;
};

Span spanOnTerrain(const GenerationContext& ctx, const Vec2& from, const Vec2& to, const std::string& what) {
  requireOnTerrain(ctx, from, what + " end 'from'");
  requireOnTerrain(ctx, to, what + " end 'to'");
  return {from, (to - from).normalized(), (to - from).norm()};
}

/// A unit icosahedron subdivided once (42 vertices, 80 triangles): the base shape of a stone.
TriangleMesh icosphere() {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  const Vec3 base[12] = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                         {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  for (const Vec3& v : base) m.vertices.push_back(v.normalized().cast<float>());
  const std::uint32_t faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const auto key = std::minmax(a, b);
    const auto it = midpoints.find(key);
    if (it != midpoints.end()) return it->second;
    const auto index = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
    midpoints.emplace(key, index);
    return index;
  };
  for (const auto& f : faces) {
    const std::uint32_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
    m.triangles.push_back({f[0], ab, ca});
    m.triangles.push_back({f[1], bc, ab});
    m.triangles.push_back({f[2], ca, bc});
    m.triangles.push_back({ab, bc, ca});
  }
  return m;
}

}  // namespace

void addStones(const GenerationContext& ctx, Rng rng) {
  const StonesSpec& s = ctx.spec.stones;
  if (s.count == 0) return;
  const bool whole = s.min_xy == s.max_xy;
  const Vec2 lo = whole ? ctx.spec.terrain.min_xy : s.min_xy;
  const Vec2 hi = whole ? ctx.spec.terrain.max_xy : s.max_xy;
  const TriangleMesh unit = icosphere();
  std::vector<std::pair<Vec2, double>> placed;
  for (int attempt = 0; attempt < 30 * s.count && static_cast<int>(placed.size()) < s.count; ++attempt) {
    const Vec2 xy(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    const double diameter = rng.uniform(s.diameter_m.min, s.diameter_m.max);
    const Vec3 scale = 0.5 * diameter * Vec3(1.0, rng.uniform(0.6, 1.0), rng.uniform(0.45, 0.8));
    const double yaw = rng.uniform(0.0, 2.0 * kPi);
    const std::uint64_t bumps_seed = rng.next();
    if (!ctx.terrain.contains(xy)) continue;
    if (std::any_of(placed.begin(), placed.end(),
                    [&](const auto& p) { return (p.first - xy).norm() < 0.5 * (p.second + diameter); })) {
      continue;
    }
    // Partly buried: the centre sits at 40 % of the half-height above the ground.
    const Vec3 center = lift(xy, ctx.terrain.height(xy) + 0.4 * scale.z());
    if (!ctx.route.clear(center, center, ctx.spec.route_margin_m + 0.5 * diameter * 1.2)) continue;
    placed.emplace_back(xy, diameter);
    TriangleMesh stone = unit;
    stone.kind = ObjectKind::Stone;
    stone.reflectivity = static_cast<float>(s.reflectivity);
    const Mat3 r = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
    Rng bumps(bumps_seed);
    for (Vec3f& v : stone.vertices) {
      const Vec3 p = v.cast<double>().cwiseProduct(scale) * bumps.uniform(0.8, 1.2);
      v = (center + r * p).cast<float>();
    }
    ctx.world.meshes.push_back(std::move(stone));
  }
}

void addBarrier(const GenerationContext& ctx, const BarrierSpec& b) {
  const auto [start, dir, length] = spanOnTerrain(ctx, b.from, b.to, "barrier");
  const int posts = std::max(2, static_cast<int>(std::lround(length / b.post_spacing_m)) + 1);
  std::vector<Vec2> foot(static_cast<std::size_t>(posts));
  std::vector<double> ground(static_cast<std::size_t>(posts));
  for (int i = 0; i < posts; ++i) {
    foot[static_cast<std::size_t>(i)] = start + dir * (length * i / (posts - 1));
    ground[static_cast<std::size_t>(i)] = ctx.terrain.height(foot[static_cast<std::size_t>(i)]);
  }
  const double post_r = 0.5 * b.post_diameter_m, rope_r = 0.5 * b.rope_diameter_m;
  World& w = ctx.world;
  for (int i = 0; i < posts; ++i) {
    const auto k = static_cast<std::size_t>(i);
    w.curves.push_back(rod(ObjectKind::Post, b.steel_reflectivity, lift(foot[k], ground[k] - 0.3),
                           lift(foot[k], ground[k] + b.height_m), post_r));
  }
  // Horizontal ropes from post to post, the top one just below the post heads.
  for (int r = 0; r < b.horizontal_ropes; ++r) {
    const double share = b.horizontal_ropes == 1 ? 1.0 : 0.15 + 0.85 * r / (b.horizontal_ropes - 1);
    Curve rope;
    rope.kind = ObjectKind::WireRope;
    rope.reflectivity = static_cast<float>(b.steel_reflectivity);
    for (int i = 0; i < posts; ++i) {
      const auto k = static_cast<std::size_t>(i);
      rope.points.push_back(
          {lift(foot[k], ground[k] + share * (b.height_m - 0.1)).cast<float>(), static_cast<float>(rope_r)});
    }
    w.curves.push_back(std::move(rope));
  }
  // Inclined ropes: from each post head to a ground anchor upslope.
  if (b.inclined_ropes) {
    for (int i = 0; i < posts; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Vec2 anchor = foot[k] + ctx.terrain.uphill() * b.anchor_distance_m;
      w.curves.push_back(rod(ObjectKind::WireRope, b.steel_reflectivity,
                             lift(foot[k], ground[k] + b.height_m - 0.1),
                             lift(anchor, ctx.terrain.height(anchor) - 0.05), rope_r));
    }
  }
  // The fine net: a vertical sheet from just below the ground to the top rope, following the
  // ground along the barrier.
  if (b.net) {
    TriangleMesh net;
    net.kind = ObjectKind::Net;
    net.reflectivity = static_cast<float>(b.net_reflectivity);
    net.return_probability = static_cast<float>(b.net_return_probability);
    const int columns = std::max(1, static_cast<int>(std::ceil(length / 0.5)));
    for (int c = 0; c <= columns; ++c) {
      const double s = length * c / columns;
      const Vec2 xy = start + dir * s;
      const double post_pos = s / length * (posts - 1);
      const auto i = static_cast<std::size_t>(std::min(static_cast<int>(post_pos), posts - 2));
      const double u = post_pos - static_cast<double>(i);
      const double top = (1.0 - u) * ground[i] + u * ground[i + 1] + b.height_m - 0.1;
      net.vertices.push_back(lift(xy, ctx.terrain.height(xy) - 0.15).cast<float>());
      net.vertices.push_back(lift(xy, top).cast<float>());
      if (c > 0) {
        const auto v = static_cast<std::uint32_t>(2 * c);
        net.triangles.push_back({v - 2, v, v + 1});
        net.triangles.push_back({v - 2, v + 1, v - 1});
      }
    }
    w.meshes.push_back(std::move(net));
  }
}

void addNetPanel(const GenerationContext& ctx, const NetPanelSpec& p) {
  TriangleMesh net;
  net.kind = ObjectKind::Net;
  net.reflectivity = static_cast<float>(p.reflectivity);
  net.return_probability = static_cast<float>(p.return_probability);
  appendQuad(net, p.origin, p.origin + p.edge_u, p.origin + p.edge_u + p.edge_v, p.origin + p.edge_v);
  ctx.world.meshes.push_back(std::move(net));
}

void addRope(const GenerationContext& ctx, const RopeSpec& r) {
  // A parabola through the ends, sag_m below the chord at its middle, in 0.5 m segments.
  const int segments = std::max(1, static_cast<int>(std::ceil((r.to - r.from).norm() / 0.5)));
  Curve rope;
  rope.kind = ObjectKind::WireRope;
  rope.reflectivity = static_cast<float>(r.reflectivity);
  for (int i = 0; i <= segments; ++i) {
    const double u = static_cast<double>(i) / segments;
    const Vec3 p = r.from + u * (r.to - r.from) - Vec3::UnitZ() * (4.0 * r.sag_m * u * (1.0 - u));
    rope.points.push_back({p.cast<float>(), static_cast<float>(0.5 * r.diameter_m)});
  }
  ctx.world.curves.push_back(std::move(rope));
}

void addScaffold(const GenerationContext& ctx, const ScaffoldSpec& s) {
  requireOnTerrain(ctx, s.position, "scaffold");
  const Vec2 ex(std::cos(s.yaw), std::sin(s.yaw)), ey(-std::sin(s.yaw), std::cos(s.yaw));
  const int bays_x = std::max(1, static_cast<int>(std::lround(s.size_m.x() / s.bay_m)));
  const int bays_y = std::max(1, static_cast<int>(std::lround(s.size_m.y() / s.bay_m)));
  auto foot = [&](int i, int j) {
    return Vec2(s.position + ex * (s.size_m.x() * i / bays_x) + ey * (s.size_m.y() * j / bays_y));
  };
  double base = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= bays_x; ++i) {
    for (int j = 0; j <= bays_y; ++j) base = std::min(base, ctx.terrain.height(foot(i, j)));
  }
  const double r = 0.5 * s.rod_diameter_m;
  const double top = base + s.size_m.z();
  // Levels of horizontal tubes: a kicker just above the ground, then every lift, and the top.
  std::vector<double> levels{base + 0.15};
  for (double z = base + s.lift_m; z < top - 0.3; z += s.lift_m) levels.push_back(z);
  levels.push_back(top);
  World& w = ctx.world;
  auto add = [&](const Vec3& a, const Vec3& b) {
    w.curves.push_back(rod(ObjectKind::ScaffoldRod, s.reflectivity, a, b, r));
  };
  for (int i = 0; i <= bays_x; ++i) {
    for (int j = 0; j <= bays_y; ++j)
      add(lift(foot(i, j), ctx.terrain.height(foot(i, j)) - 0.05), lift(foot(i, j), top));
  }
  for (const double z : levels) {
    for (int j = 0; j <= bays_y; ++j) add(lift(foot(0, j), z), lift(foot(bays_x, j), z));
    for (int i = 0; i <= bays_x; ++i) add(lift(foot(i, 0), z), lift(foot(i, bays_y), z));
  }
  // Diagonal braces on the two long faces, alternating direction bay by bay.
  for (std::size_t l = 0; l + 1 < levels.size(); ++l) {
    for (int i = 0; i < bays_x; ++i) {
      for (const int j : {0, bays_y}) {
        const bool up = (i + static_cast<int>(l)) % 2 == 0;
        add(lift(foot(i, j), levels[l + (up ? 0 : 1)]), lift(foot(i + 1, j), levels[l + (up ? 1 : 0)]));
      }
    }
  }
}

void addBox(const GenerationContext& ctx, const BoxSpec& b) {
  requireOnTerrain(ctx, b.position, "box");
  const Mat3 r = Eigen::AngleAxisd(b.yaw, Vec3::UnitZ()).toRotationMatrix();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec2& c : {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1), Vec2(0, 0)}) {
    const Vec3 corner = r * Vec3(0.5 * b.size_m.x() * c.x(), 0.5 * b.size_m.y() * c.y(), 0.0);
    const double z = ctx.terrain.height(b.position + corner.head<2>());
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  // Level top at size_z above the highest ground under the box, bottom just below the lowest.
  const double bottom = lo - 0.02, top = hi + b.size_m.z();
  TriangleMesh mesh;
  mesh.kind = ObjectKind::Box;
  mesh.reflectivity = static_cast<float>(b.reflectivity);
  appendBox(mesh, lift(b.position, 0.5 * (bottom + top)),
            Vec3(0.5 * b.size_m.x(), 0.5 * b.size_m.y(), 0.5 * (top - bottom)), b.yaw);
  ctx.world.meshes.push_back(std::move(mesh));
}

void addStairs(const GenerationContext& ctx, const StairsSpec& s) {
  const auto [start, dir, length] = spanOnTerrain(ctx, s.from, s.to, "stairs");
  const Vec2 side(-dir.y(), dir.x());
  const double yaw = std::atan2(dir.y(), dir.x());
  const int steps = std::max(1, static_cast<int>(std::ceil(length / s.tread_m)));
  const double tread = length / steps;
  TriangleMesh mesh;
  mesh.kind = ObjectKind::Stairs;
  mesh.reflectivity = static_cast<float>(s.reflectivity);
  std::vector<Vec3> step_tops;
  for (int i = 0; i < steps; ++i) {
    const Vec2 center = start + dir * ((i + 0.5) * tread);
    double lo = std::numeric_limits<double>::infinity();
    for (const double a : {-0.5, 0.5}) {
      for (const double c : {-0.5, 0.5})
        lo = std::min(lo, ctx.terrain.height(center + dir * (a * tread) + side * (c * s.width_m)));
    }
    const double top = ctx.terrain.height(center) + 0.08;
    const double bottom = lo - 0.15;
    appendBox(mesh, lift(center, 0.5 * (top + bottom)),
              Vec3(0.5 * tread, 0.5 * s.width_m, 0.5 * (top - bottom)), yaw);
    step_tops.push_back(lift(center, top));
  }
  ctx.world.meshes.push_back(std::move(mesh));
  if (!s.handrail) return;
  // Posts every ~2 m on the right-hand side, joined by a rail 1 m above the steps.
  constexpr double kRailHeight = 1.0, kPostSpacing = 2.0, kRailRadius = 0.02;
  const int posts = std::max(2, static_cast<int>(std::ceil(length / kPostSpacing)) + 1);
  const Vec2 offset = -side * (0.5 * s.width_m + 0.05);
  Curve rail;
  rail.kind = ObjectKind::Stairs;
  rail.reflectivity = static_cast<float>(s.reflectivity);
  for (int p = 0; p < posts; ++p) {
    const double u = static_cast<double>(p) / (posts - 1);
    const auto k = std::min(step_tops.size() - 1, static_cast<std::size_t>(u * static_cast<double>(steps)));
    const Vec2 xy = start + dir * (u * length) + offset;
    const double top = step_tops[k].z() + kRailHeight;
    ctx.world.curves.push_back(rod(ObjectKind::Stairs, s.reflectivity, lift(xy, ctx.terrain.height(xy) - 0.1),
                                   lift(xy, top), kRailRadius));
    rail.points.push_back({lift(xy, top).cast<float>(), static_cast<float>(kRailRadius)});
  }
  ctx.world.curves.push_back(std::move(rail));
}

}  // namespace slopenav::world::detail
