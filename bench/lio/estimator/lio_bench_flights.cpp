#include "lio_bench_flights.hpp"

#include <algorithm>
#include <array>

#include "slopenav/world/world_generator.hpp"

namespace slopenav::bench {

namespace {

// The inspection: the scenario's route cut after this much length, flown at this speed.
constexpr double kInspectionLengthM = 120.0;
constexpr double kInspectionSpeedMps = 1.5;
// The aggressive flight: cruise speed, height above the slope, corners of the zig-zag.
constexpr double kAggressiveSpeedMps = 3.0;
constexpr double kAggressiveHeightM = 2.5;
constexpr std::array<double, 2> kZigZagY{26.0, 40.0};  // across the stone field
constexpr double kZigZagStartX = 4.0, kZigZagStepX = 6.0;
constexpr int kZigZagCorners = 9;
// Slack for accelerating, turning and the slow final approach, s.
constexpr double kRouteSlackS = 6.0;

/// The pilot hovers first (centred sticks), whatever the script's own timed segments were.
void hoverFirst(vehicle::PilotScript& pilot) {
  pilot.segments.clear();
  vehicle::PilotSegment hover;
  hover.start_s = 0.0;
  hover.duration_s = kInitialHoverS;
  pilot.segments.push_back(hover);
}

/// Time to fly the route at the script's speed, with the hover before and the slack after.
TimeNs flightTime(const sim::Scenario& scenario) {
  std::vector<Vec3> route{scenario.world.start_position};
  for (const auto& w : scenario.pilot.waypoints) route.push_back(w.position);
  return fromSeconds(kInitialHoverS + world::polylineLength(route) / scenario.pilot.speed_mps + kRouteSlackS);
}

}  // namespace

LioBenchFlight inspectionFlight(const std::filesystem::path& config_dir) {
  LioBenchFlight f;
  f.name = "inspection";
  f.scenario = sim::Scenario::load(sim::resolveScenario("field-bnd1", config_dir));
  vehicle::PilotScript& pilot = f.scenario.pilot;
  // The first waypoints that make the length; the world stays the scenario's (cleared along the
  // whole route).
  std::vector<vehicle::PilotWaypoint> kept;
  Vec3 previous = f.scenario.world.start_position;
  double length = 0.0;
  for (const auto& w : pilot.waypoints) {
    if (length >= kInspectionLengthM) break;
    length += (w.position - previous).norm();
    previous = w.position;
    kept.push_back({w.position, 0.0});
  }
  pilot.waypoints = kept;
  pilot.speed_mps = kInspectionSpeedMps;
  hoverFirst(pilot);
  f.duration = flightTime(f.scenario);
  f.description = "field-bnd1: up the access and along the netted barrier in dense vegetation at 1.5 m/s";
  return f;
}

LioBenchFlight aggressiveFlight(const std::filesystem::path& config_dir) {
  LioBenchFlight f;
  f.name = "aggressive";
  f.scenario = sim::Scenario::load(sim::resolveScenario("field-yiu-hing", config_dir));
  world::ScenarioWorldSpec& spec = f.scenario.world;
  const world::TerrainField terrain(spec.world.terrain, spec.seed);
  const auto above_ground = [&](double x, double y) {
    return Vec3(x, y, terrain.height(x, y) + kAggressiveHeightM);
  };

  spec.start_position = above_ground(-2.0, 24.0);
  spec.start_yaw = degToRad(90.0);
  vehicle::PilotScript& pilot = f.scenario.pilot;
  pilot.waypoints.clear();
  for (int i = 0; i < kZigZagCorners; ++i) {
    const double y = kZigZagY[static_cast<std::size_t>((i + 1) % 2)];
    pilot.waypoints.push_back({above_ground(kZigZagStartX + kZigZagStepX * i, y), 0.0});
  }
  // The world is generated around the new route: trunks, canopy and stones keep clear of it.
  spec.world.route = {spec.start_position};
  for (const auto& w : pilot.waypoints) spec.world.route.push_back(w.position);

  pilot.speed_mps = kAggressiveSpeedMps;
  // Gain switch 2: full stick means twice the gain-0 speeds (vehicle.yaml gain_factors), and
  // the pilot knows it.
  pilot.gain_level = 2;
  pilot.full_stick_speed_mps *= 2.0;
  pilot.full_stick_climb_mps *= 2.0;
  pilot.arrival_radius_m = 1.0;  // a fast pilot cuts the corners
  hoverFirst(pilot);
  f.duration = flightTime(f.scenario);
  f.description =
      "field-yiu-hing: zig-zag over the 28 deg landslide slope at 3 m/s with full-stick yaw in the turns";
  return f;
}

std::vector<LioBenchFlight> lioBenchFlights(const std::filesystem::path& config_dir, double max_duration_s) {
  std::vector<LioBenchFlight> flights{inspectionFlight(config_dir), aggressiveFlight(config_dir)};
  if (max_duration_s > 0.0) {
    for (auto& f : flights) f.duration = std::min(f.duration, fromSeconds(max_duration_s));
  }
  for (auto& f : flights) f.scenario.duration_s = toSeconds(f.duration);
  return flights;
}

}  // namespace slopenav::bench
