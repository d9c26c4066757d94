// Trees (trunk, several levels of branches tapering to 1-2 cm, leaf clusters at the finest
// tips) and the vines that hang from their branches.

#include <algorithm>
#include <cmath>

#include "generation.hpp"

namespace slopenav::world::detail {

namespace {

struct BranchSeed {
  Vec3 base;
  Vec3 direction;  // unit
  double length;
  double base_radius;
  double tip_radius;
  int segments;
  int level;  // 0: trunk
};

/// A point where a vine may hang from.
struct VineAnchor {
  Vec3 point;
  double radius;
};

Vec3 perpendicularTo(const Vec3& v) {
  const Vec3 helper = std::fabs(v.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  return v.cross(helper).normalized();
}

class TreeBuilder {
 public:
  TreeBuilder(const GenerationContext& ctx, TriangleMesh& foliage, std::vector<VineAnchor>& anchors)
      : ctx_(ctx), trees_(ctx.spec.trees), foliage_(foliage), anchors_(anchors) {}

  void grow(const BranchSeed& seed, Rng& rng) {
    // Polyline: each step bends a little at random and slightly upward (toward the light).
    std::vector<Vec3> points{seed.base};
    Vec3 dir = seed.direction;
    const double step = seed.length / seed.segments;
    const double wander = seed.level == 0 ? 0.04 : 0.18;
    const double rise = seed.level == 0 ? 0.0 : 0.08;
    for (int i = 0; i < seed.segments; ++i) {
      dir =
          (dir + wander * Vec3(rng.normal(), rng.normal(), rng.normal()) + rise * Vec3::UnitZ()).normalized();
      points.push_back(points.back() + dir * step);
    }
    auto radius_at = [&](double u) { return seed.base_radius + u * (seed.tip_radius - seed.base_radius); };
    // Keep segments up to the first that would come too close to the route (or dive into the
    // ground); the rest of the branch, and its children, are pruned.
    std::size_t kept = 0;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const double r = radius_at(static_cast<double>(i) / seed.segments);
      const bool thin = 2.0 * r < ctx_.spec.thin_branch_diameter_m && seed.level > 0;
      const double margin = (thin ? ctx_.spec.thin_margin_m : ctx_.spec.route_margin_m) + r;
      if (!ctx_.route.clear(points[i], points[i + 1], margin)) break;
      if (seed.level > 0 &&
          points[i + 1].z() < ctx_.terrain.height(points[i + 1].x(), points[i + 1].y()) + 0.1)
        break;
      ++kept;
    }
    if (kept == 0) return;
    Curve curve;
    curve.kind = seed.level == 0 ? ObjectKind::Trunk : ObjectKind::Branch;
    curve.reflectivity = static_cast<float>(trees_.reflectivity);
    for (std::size_t i = 0; i <= kept; ++i) {
      curve.points.push_back(
          {points[i].cast<float>(), static_cast<float>(radius_at(static_cast<double>(i) / seed.segments))});
    }
    ctx_.world.curves.push_back(std::move(curve));
    const double kept_share = static_cast<double>(kept) / seed.segments;
    if (seed.level >= 1 && seed.level <= 2) {
      const Vec3& mid = points[(kept + 1) / 2];
      anchors_.push_back({mid, radius_at(0.5 * kept_share)});
    }
    if (seed.level >= trees_.branch_levels) {
      if (kept == static_cast<std::size_t>(seed.segments) && rng.uniform() < trees_.foliage.tip_probability) {
        addLeafCluster(points.back(), rng);
      }
      return;
    }
    // Children along the kept part of this branch.
    const int children = seed.level == 0 ? trees_.first_level_branches : trees_.child_branches;
    const double u_min = seed.level == 0 ? trees_.crown_start : 0.3;
    for (int c = 0; c < children; ++c) {
      const double u = std::min(kept_share, rng.uniform(u_min, 0.95));
      if (u < u_min) break;
      const double along = u * seed.segments;
      const std::size_t i = std::min(static_cast<std::size_t>(along), kept - 1);
      const Vec3 base = points[i] + (along - static_cast<double>(i)) * (points[i + 1] - points[i]);
      const Vec3 parent_dir = (points[i + 1] - points[i]).normalized();
      BranchSeed child;
      child.level = seed.level + 1;
      child.base = base;
      if (seed.level == 0) {
        const double azimuth = rng.uniform(0.0, 2.0 * kPi);
        const double elevation = degToRad(rng.uniform(10.0, 50.0));
        child.direction = {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                           std::sin(elevation)};
        child.length = seed.length * rng.uniform(0.18, 0.32) * (1.0 - 0.4 * u);
      } else {
        const Vec3 axis =
            Eigen::AngleAxisd(rng.uniform(0.0, 2.0 * kPi), parent_dir) * perpendicularTo(parent_dir);
        child.direction = Eigen::AngleAxisd(degToRad(rng.uniform(30.0, 65.0)), axis) * parent_dir;
        child.length = seed.length * rng.uniform(0.35, 0.55);
      }
      const double min_radius = 0.5 * trees_.min_branch_diameter_m;
      child.base_radius = std::max(min_radius, 0.6 * radius_at(u));
      child.tip_radius =
          child.level == trees_.branch_levels ? min_radius : std::max(min_radius, 0.45 * child.base_radius);
      child.segments = std::max(2, 5 - child.level);
      grow(child, rng);
    }
  }

 private:
  void addLeafCluster(const Vec3& center, Rng& rng) {
    const FoliageSpec& f = trees_.foliage;
    const double reach = f.cluster_radius_m + f.leaf_size_m;
    if (!ctx_.route.clear(center, center, ctx_.spec.route_margin_m + reach)) return;
    if (center.z() < ctx_.terrain.height(center.x(), center.y()) + reach) return;
    for (int i = 0; i < f.leaves_per_cluster; ++i) {
      const Vec3 c = center + f.cluster_radius_m * randomInUnitBall(rng);
      const Vec3 normal = randomUnitVector(rng);
      const Vec3 e1 = perpendicularTo(normal) * (0.5 * f.leaf_size_m);
      const Vec3 e2 = normal.cross(e1);
      appendQuad(foliage_, c - e1 - e2, c + e1 - e2, c + e1 + e2, c - e1 + e2);
    }
  }

  const GenerationContext& ctx_;
  const TreesSpec& trees_;
  TriangleMesh& foliage_;
  std::vector<VineAnchor>& anchors_;
};

void addVine(const GenerationContext& ctx, const VineAnchor& anchor, Rng& rng) {
  const VinesSpec& v = ctx.spec.vines;
  const Vec3 top = anchor.point - Vec3::UnitZ() * anchor.radius;
  const double ground = ctx.terrain.height(top.x(), top.y());
  const double length = std::min(rng.uniform(v.length_m.min, v.length_m.max), top.z() - ground - 0.3);
  if (length < 0.3) return;
  constexpr int kSegments = 6;
  // Hangs nearly straight down, with a slight random curl.
  std::vector<Vec3> points{top};
  const double step = length / kSegments;
  for (int i = 0; i < kSegments; ++i) {
    const Vec3 drift(rng.normal(0.0, 0.08), rng.normal(0.0, 0.08), -1.0);
    points.push_back(points.back() + drift.normalized() * step);
  }
  const double margin = ctx.spec.thin_margin_m + 0.5 * v.diameter_m;
  std::size_t kept = 0;
  while (kept + 1 < points.size() && ctx.route.clear(points[kept], points[kept + 1], margin)) ++kept;
  if (kept == 0) return;
  Curve curve;
  curve.kind = ObjectKind::Vine;
  curve.reflectivity = static_cast<float>(v.reflectivity);
  for (std::size_t i = 0; i <= kept; ++i)
    curve.points.push_back({points[i].cast<float>(), static_cast<float>(0.5 * v.diameter_m)});
  ctx.world.curves.push_back(std::move(curve));
}

}  // namespace

void addVegetation(const GenerationContext& ctx, Rng rng) {
  const TreesSpec& trees = ctx.spec.trees;
  const TerrainSpec& terrain = ctx.spec.terrain;
  const bool whole = trees.min_xy == trees.max_xy;
  const Vec2 lo = whole ? terrain.min_xy : trees.min_xy;
  const Vec2 hi = whole ? terrain.max_xy : trees.max_xy;
  const double area = (hi - lo).prod();
  const int target = static_cast<int>(std::lround(trees.density_per_100m2 * area / 100.0));
  std::vector<Vec2> trunks;
  std::vector<VineAnchor> anchors;
  Rng placement = rng.fork(1);
  for (int attempt = 0; attempt < 20 * target && static_cast<int>(trunks.size()) < target; ++attempt) {
    const Vec2 xy(placement.uniform(lo.x(), hi.x()), placement.uniform(lo.y(), hi.y()));
    const double height = placement.uniform(trees.height_m.min, trees.height_m.max);
    const double diameter = placement.uniform(trees.trunk_diameter_m.min, trees.trunk_diameter_m.max);
    const std::uint64_t shape_seed = placement.next();
    if (ctx.keep_out.blocks(xy, 0.5 * diameter)) continue;
    if (std::any_of(trunks.begin(), trunks.end(),
                    [&](const Vec2& t) { return (t - xy).norm() < trees.min_spacing_m; }))
      continue;
    const double ground = ctx.terrain.height(xy);
    const Vec3 base = lift(xy, ground - 0.3);
    const Vec3 top = lift(xy, ground + height);
    if (!ctx.route.clear(base, top, ctx.spec.route_margin_m + 0.5 * diameter + 0.1)) continue;
    trunks.push_back(xy);
    Rng shape(shape_seed);
    // A slight lean, like trees on a slope.
    const Vec3 lean = Vec3(shape.normal(0.0, 0.05), shape.normal(0.0, 0.05), 1.0).normalized();
    TriangleMesh foliage;
    foliage.kind = ObjectKind::Foliage;
    foliage.reflectivity = static_cast<float>(trees.foliage.reflectivity);
    foliage.return_probability = static_cast<float>(trees.foliage.return_probability);
    TreeBuilder builder(ctx, foliage, anchors);
    builder.grow(BranchSeed{base, lean, height + 0.3, 0.5 * diameter, 0.15 * diameter, 5, 0}, shape);
    if (!foliage.triangles.empty()) ctx.world.meshes.push_back(std::move(foliage));
  }
  if (anchors.empty()) return;
  Rng vines = rng.fork(2);
  for (int i = 0; i < ctx.spec.vines.count; ++i) {
    const VineAnchor& anchor = anchors[static_cast<std::size_t>(vines.uniformIndex(anchors.size()))];
    addVine(ctx, anchor, vines);
  }
}

}  // namespace slopenav::world::detail
