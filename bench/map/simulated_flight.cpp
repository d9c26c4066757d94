#include "simulated_flight.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "slopenav/eval/truth_registration.hpp"
#include "slopenav/sim/scenario.hpp"
#include "slopenav/sim/simulator.hpp"
#include "slopenav/sim/unassisted_flight.hpp"

namespace slopenav::bench {

namespace {

constexpr double kMinLegLength = 1e-3;                    // m: shorter legs carry no direction
const double kCollinearCosine = std::cos(degToRad(1.0));  // legs within 1 deg continue a run
// The rate of the manual controller in the unassisted mode (as `slopenav sim` flies it).
constexpr double kControlRateHz = 100.0;
// The pilot keeps this margin of stick above the cruise speed, so that the speed feedback of
// his hands can hold it.
constexpr double kStickMargin = 1.25;

// The lowest gain switch position whose full stick reaches the cruise speed with margin (the
// highest if none does), and the speed a full stick then means.
std::pair<int, double> gainFor(double speed, const vehicle::ManualFlightParams& flight) {
  int level = static_cast<int>(flight.gain_factors.size()) - 1;
  for (int k = 0; k <= level; ++k) {
    if (flight.full_stick_speed_mps * flight.gain_factors[static_cast<std::size_t>(k)] >=
        kStickMargin * speed) {
      level = k;
      break;
    }
  }
  return {level, flight.full_stick_speed_mps * flight.gain_factors[static_cast<std::size_t>(level)]};
}

}  // namespace

StraightRun longestStraightRun(const std::vector<Vec3>& route) {
  if (route.empty()) throw std::invalid_argument("longestStraightRun: empty route");
  StraightRun best{route.front(), route.front()};
  StraightRun current = best;
  Vec3 direction = Vec3::Zero();
  for (std::size_t i = 1; i < route.size(); ++i) {
    const Vec3 leg = route[i] - route[i - 1];
    if (leg.norm() < kMinLegLength) continue;
    const Vec3 d = leg.normalized();
    if (direction.dot(d) < kCollinearCosine) current.start = route[i - 1];
    current.end = route[i];
    direction = d;
    if (current.length() > best.length()) best = current;
  }
  return best;
}

SimulatedFlight recordSimulatedFlight(const SimulatedFlightConfig& c) {
  sim::Scenario scenario = sim::Scenario::load(sim::resolveScenario(c.scenario, c.config_dir));
  const sim::SimulatorConfig sim_config = sim::SimulatorConfig::load(c.config_dir);

  // The world keeps the scenario's route (the generator clears it); only the drone's start and
  // the pilot's script change: hover at the run's start facing along it, then fly to its end.
  SimulatedFlight out;
  out.scenario = scenario.name;
  out.run = longestStraightRun(scenario.world.world.route);
  const Vec3 along = out.run.end - out.run.start;
  scenario.world.start_position = out.run.start;
  scenario.world.start_yaw =
      std::hypot(along.x(), along.y()) > kMinLegLength ? std::atan2(along.y(), along.x()) : 0.0;
  vehicle::PilotScript& pilot = scenario.pilot;
  pilot.waypoints = {vehicle::PilotWaypoint{out.run.end, 0.0}};
  pilot.segments.clear();
  pilot.speed_mps = c.speed;
  std::tie(pilot.gain_level, pilot.full_stick_speed_mps) =
      gainFor(c.speed, sim_config.vehicle.vehicle.manual_flight);

  const std::uint64_t seed = c.seed.value_or(scenario.world.seed);
  const double duration = c.duration > 0.0 ? c.duration : out.run.length() / std::max(c.speed, 1e-3);
  spdlog::info("bench map: simulating '{}', a {:.1f} m straight run at {} m/s for {:.1f} s", scenario.name,
               out.run.length(), c.speed, duration);
  sim::Simulator sim(scenario, sim_config, seed);
  out.pattern = sim.lidar().pattern();
  eval::TruthRegistration registration(sim_config.lidar.body_from_lidar);
  sim::flyUnassisted(sim, fromSeconds(duration), kControlRateHz,
                     [&](const sim::Simulator& s, const sim::SensorOutputs& o) {
                       if (o.imu) registration.addTruth(s.truthOdometry());
                       if (o.lidar) registration.addFrame(*o.lidar);
                       while (auto frame = registration.takeRegistered())
                         out.frames.push_back(std::move(*frame));
                     });
  out.contacts = sim.contacts().size();
  spdlog::info("bench map: recorded {} frames, {} contacts", out.frames.size(), out.contacts);
  return out;
}

}  // namespace slopenav::bench
