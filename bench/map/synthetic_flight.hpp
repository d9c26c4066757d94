#pragma once
// A self-contained source of registered Mid-360 frames for the map benchmark: a dense synthetic
// stand of thin vertical trunks on a slope under open sky, scanned with the Mid-360 pattern
// from a drone flying through it. Deterministic for a seed.
//
// What a frame holds, as the localization module would deliver it: the returns in the world
// frame with their firing times, the invalid returns (sky and anything beyond the sensor's
// range; and, like a real Mid-360, a share of the returns of objects within 1 m: 80 % at
// 0.1 m falling to 10 % at 1 m) with their firing time and line, and the sensor trajectory
// sampled at 200 Hz over the frame.

#include <cstdint>
#include <vector>

#include "slopenav/msgs/mid360_pattern.hpp"
#include "slopenav/msgs/registered_frame.hpp"

namespace slopenav::bench {

struct SyntheticFlightConfig {
  double duration = 6.0;           ///< s
  double speed = 2.0;              ///< m/s, along world x
  double frame_rate = 30.0;        ///< Hz
  double flight_height = 1.5;      ///< m above the slope at the path
  double slope_deg = 20.0;         ///< the ground rises along world y
  double trunk_spacing = 0.7;      ///< m, mean spacing of the jittered grid of trunks
  double trunk_radius_min = 0.01;  ///< m (twigs and wires)
  double trunk_radius_max = 0.15;  ///< m
  double trunk_height_min = 1.0;   ///< m above the ground
  double trunk_height_max = 8.0;   ///< m
  double lane_half_width = 0.8;    ///< m kept clear around the path
  double stand_margin = 15.0;      ///< m of forest around the path
  double sensor_range = 40.0;      ///< m: no return beyond (Mid-360 at 10 % reflectivity)
  double range_noise = 0.01;       ///< m, standard deviation along the beam
  std::uint64_t seed = 1;
};

std::vector<msgs::RegisteredFrame> makeSyntheticFlight(const SyntheticFlightConfig& config,
                                                       const msgs::Mid360Pattern& pattern);

}  // namespace slopenav::bench
