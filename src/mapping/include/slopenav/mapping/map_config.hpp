#pragma once
// Parameters of the robocentric occupancy map (config/map.yaml).
//
// Defaults are the field configuration of the paper's released code (resolution 0.1 m,
// p_hit / p_miss / p_free / p_occ = 0.9 / 0.4 / 0.4 / 0.6, clamp [0.12, 0.95], ray range
// 0.2-10 m, sliding threshold 0.5 m) and the paper's 1 m near-range blind distance of the
// Mid-360. Lengths in metres.

#include <optional>
#include <string>

#include "slopenav/common/config.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::mapping {

/// The robot-centred window: a ring buffer whose side lengths are powers of two.
struct WindowConfig {
  /// Cells per axis (x, y, z), each a power of two. 256 x 256 x 128 at 0.1 m is
  /// 25.6 x 25.6 x 12.8 m: the 10 m ray range fits around the sensor horizontally, and the
  /// vertical extent covers ground and canopy of a slope flight.
  Vec3i size_cells{256, 256, 128};
  /// The window follows the sensor only when the sensor is farther than this from the window
  /// centre along an axis, and then by the excess only: at flight speed that is one slab at a
  /// time, and hovering near a cell border never makes the window oscillate.
  double slide_threshold = 0.5;
};

/// The Bayesian log-odds update (the paper's equations for P, L and L_1:k).
struct ProbabilityConfig {
  double p_hit = 0.9;   ///< measurement probability of a cell a point ends in
  double p_miss = 0.4;  ///< measurement probability of a cell a ray crosses
  double p_min = 0.12;  ///< clamp of the fused probability, low end
  double p_max = 0.95;  ///< clamp of the fused probability, high end
  double p_occ = 0.6;   ///< Occupied iff P >= p_occ
  double p_free = 0.4;  ///< Known Free iff P <= p_free; Unknown in between
};

struct RayConfig {
  double range_min = 0.2;           ///< points closer to their origin are skipped (the drone itself)
  double range_max = 10.0;          ///< farther points clear up to this range and never hit
  double sanity_distance = 1000.0;  ///< farther points are absurd: skipped and counted
};

struct InflationConfig {
  /// Occupied inflation radius: the user-defined avoidance distance (default the drone's size).
  double r_occ = 0.3;
  /// Unknown inflation radius. Default = r_occ: an Unknown cell may hide an obstacle, so it
  /// deserves the same clearance as a known one (the field configuration also uses equal radii).
  double r_unk = 0.3;
  /// The paper's Unknown Grid Cells Inflation; off = ROG-Map's occupied-only inflation.
  bool unknown_inflation = true;
};

struct InfinitePointsConfig {
  /// The paper's Infinite Points Ray Casting; off = invalid returns are ignored.
  bool enabled = true;
  /// An invalid return with an Occupied cell within this distance along its beam is a
  /// near-range blind point (the Mid-360 loses 10-80 % of the returns of objects within 1 m).
  double blind_check_range = 1.0;
  /// Length of the free ray cast for an infinite point, clipped at the window border. Default:
  /// the ray range, so that no ray of either kind clears beyond range_max (the issue allows the
  /// window border or the ray range; this is the cheaper and the more consistent of the two).
  double ray_length = 10.0;
};

struct FrontierConfig {
  /// The paper's Incremental Frontiers Update; off = no N_f counters, and box queries of
  /// Occupied + Frontier cells answer Occupied + all Unknown cells (the safe superset).
  bool enabled = true;
};

/// A constraint of the configuration that does not hold.
struct ConfigViolation {
  std::string key;  ///< dotted key, as in config/map.yaml
  std::string what;
};

struct MapConfig {
  double resolution = 0.1;  ///< cell side, m
  /// Threads that update the map: the caller and threads - 1 of the map's own. A power of two,
  /// at most 8 and at most the window's y side / 4. The map after a frame does not depend on it
  /// (the members write disjoint cells); the update time does.
  int threads = 2;
  WindowConfig window;
  ProbabilityConfig probability;
  RayConfig rays;
  InflationConfig inflation;
  InfinitePointsConfig infinite_points;
  FrontierConfig frontiers;

  /// Reads config/map.yaml (all keys optional; see that file for meanings and ranges) and checks
  /// the cross-key constraints (p_min <= p_free < 0.5 < p_occ <= p_max, range_min < range_max,
  /// power-of-two window, counters that fit their 16 bits).
  static MapConfig fromYaml(const ConfigNode& node);

  /// The first cross-key constraint that does not hold (the per-key ranges are checked when
  /// reading), or nullopt.
  std::optional<ConfigViolation> check() const;
};

}  // namespace slopenav::mapping
