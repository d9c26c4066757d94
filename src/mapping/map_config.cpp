#include "slopenav/mapping/map_config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "slopenav/mapping/ring_window.hpp"

namespace slopenav::mapping {

namespace {

// The counters are 16-bit: a ball of at most ~65,000 cells, i.e. a radius below 25 cells.
constexpr double kMaxInflationRadiusCells = 24.0;
constexpr int kMinWindowSide = 4;
constexpr int kMaxWindowSide = 4096;
constexpr double kMaxWindowCells = 268'435'456.0;  // 2^28 cells: 2 GiB at 8 bytes per cell
constexpr int kMaxThreads = 8;

bool isPowerOfTwo(int n) { return n > 0 && (n & (n - 1)) == 0; }

void readWindow(const ConfigNode& node, WindowConfig& w) {
  Vec3 size = w.size_cells.cast<double>();
  node.read("size_cells", size, Range::closed(kMinWindowSide, kMaxWindowSide));
  for (int a = 0; a < 3; ++a) {
    if (size[a] != std::floor(size[a]) || !isPowerOfTwo(static_cast<int>(size[a]))) {
      node.fail("size_cells", fmt::format("expected powers of two in [{}, {}], got {}", kMinWindowSide,
                                          kMaxWindowSide, size[a]));
    }
  }
  w.size_cells = size.cast<int>();
  node.read("slide_threshold", w.slide_threshold, Range::closed(0.0, 100.0));
}

void readProbability(const ConfigNode& node, ProbabilityConfig& p) {
  const Range above_half{0.5, 0.9999, true, false};
  const Range below_half{0.0001, 0.5, false, true};
  node.read("p_hit", p.p_hit, above_half);
  node.read("p_miss", p.p_miss, below_half);
  node.read("p_min", p.p_min, below_half);
  node.read("p_max", p.p_max, above_half);
  node.read("p_occ", p.p_occ, above_half);
  node.read("p_free", p.p_free, below_half);
}

void readRays(const ConfigNode& node, RayConfig& r) {
  node.read("range_min", r.range_min, Range::closed(0.0, 100.0));
  node.read("range_max", r.range_max, Range{0.0, 1000.0, true, false});
  node.read("sanity_distance", r.sanity_distance, Range{0.0, 1e5, true, false});
}

void readInflation(const ConfigNode& node, InflationConfig& i) {
  node.read("r_occ", i.r_occ, Range::closed(0.0, 10.0));
  node.read("r_unk", i.r_unk, Range::closed(0.0, 10.0));
  node.read("unknown_inflation", i.unknown_inflation);
}

void readInfinitePoints(const ConfigNode& node, InfinitePointsConfig& f) {
  node.read("enabled", f.enabled);
  node.read("blind_check_range", f.blind_check_range, Range::closed(0.0, 10.0));
  node.read("ray_length", f.ray_length, Range{0.0, 1000.0, true, false});
}

}  // namespace

MapConfig MapConfig::fromYaml(const ConfigNode& node) {
  MapConfig c;
  node.read("resolution", c.resolution, Range::closed(0.01, 1.0));
  node.read("threads", c.threads, 1, kMaxThreads);
  if (auto n = node.optionalChild("window")) readWindow(*n, c.window);
  if (auto n = node.optionalChild("probability")) readProbability(*n, c.probability);
  if (auto n = node.optionalChild("rays")) readRays(*n, c.rays);
  if (auto n = node.optionalChild("inflation")) readInflation(*n, c.inflation);
  if (auto n = node.optionalChild("infinite_points")) readInfinitePoints(*n, c.infinite_points);
  if (auto n = node.optionalChild("frontiers")) n->read("enabled", c.frontiers.enabled);
  if (auto v = c.check()) node.fail(v->key, v->what);
  return c;
}

std::optional<ConfigViolation> MapConfig::check() const {
  const ProbabilityConfig& p = probability;
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    return ConfigViolation{"resolution", "must be positive"};
  if (!(p.p_free < 0.5 && p.p_occ > 0.5)) {
    return ConfigViolation{"probability.p_free", "needs p_free < 0.5 < p_occ, so that the prior is Unknown"};
  }
  if (!(p.p_min <= p.p_free)) {
    return ConfigViolation{"probability.p_min", "needs p_min <= p_free, or no cell could ever be Known Free"};
  }
  if (!(p.p_max >= p.p_occ)) {
    return ConfigViolation{"probability.p_max", "needs p_max >= p_occ, or no cell could ever be Occupied"};
  }
  if (!(rays.range_min < rays.range_max))
    return ConfigViolation{"rays.range_min", "needs range_min < range_max"};
  if (!(rays.sanity_distance >= rays.range_max)) {
    return ConfigViolation{"rays.sanity_distance", "needs sanity_distance >= range_max"};
  }
  for (const auto& [key, r] :
       {std::pair{"inflation.r_occ", inflation.r_occ}, std::pair{"inflation.r_unk", inflation.r_unk}}) {
    if (!(r >= 0.0) || r / resolution > kMaxInflationRadiusCells) {
      return ConfigViolation{key, fmt::format("must be in [0, {:g}] m at this resolution (16-bit counters)",
                                              kMaxInflationRadiusCells * resolution)};
    }
  }
  const Vec3i& size = window.size_cells;
  double cells = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (size[a] < kMinWindowSide || size[a] > kMaxWindowSide || !isPowerOfTwo(size[a])) {
      return ConfigViolation{"window.size_cells", "each side must be a power of two in [4, 4096]"};
    }
    cells *= size[a];
  }
  if (cells > kMaxWindowCells) return ConfigViolation{"window.size_cells", "more than 2^28 cells"};
  if (!isPowerOfTwo(threads) || threads > kMaxThreads) {
    return ConfigViolation{"threads", fmt::format("must be 1, 2, 4 or 8, got {}", threads)};
  }
  // Each member owns stripes of one brick along y (SlotOwner).
  if (threads * RingWindow::kBrickSide > size.y()) {
    return ConfigViolation{"threads", fmt::format("at most {} for a window {} cells wide along y",
                                                  std::max(1, size.y() / RingWindow::kBrickSide), size.y())};
  }
  const double smallest_side = size.minCoeff() * resolution;
  if (!(window.slide_threshold >= 0.0) || window.slide_threshold > smallest_side / 4.0) {
    return ConfigViolation{
        "window.slide_threshold",
        fmt::format("must be in [0, {:g}] m (a quarter of the smallest window side)", smallest_side / 4.0)};
  }
  return std::nullopt;
}

}  // namespace slopenav::mapping
