#include "slopenav/nav/nav_config.hpp"

#include <fmt/format.h>

namespace slopenav::nav {

const char* toString(Localization localization) {
  return localization == Localization::Lio ? "lio" : "external";
}

TakeoffSettings TakeoffSettings::fromYaml(const ConfigNode& node) {
  TakeoffSettings t;
  node.read("on_ground", t.on_ground);
  node.read("stick", t.stick, Range{0.0, 1.0, true, false});
  node.read("height_m", t.climb.height_m, Range::closed(0.3, 10.0));
  node.read("speed_mps", t.climb.speed_mps, Range{0.0, 2.0, true, false});
  node.read("half_width_m", t.climb.half_width_m, Range::closed(0.05, 2.0));
  node.read("clearance_m", t.climb.clearance_m, Range::closed(0.0, 2.0));
  return t;
}

NavSettings NavSettings::fromYaml(const ConfigNode& node) {
  NavSettings s;
  node.read("path_rate_hz", s.path_rate_hz, Range::closed(1.0, 100.0));
  node.read("mpc_rate_hz", s.mpc_rate_hz, Range::closed(10.0, 1000.0));
  node.read("joystick_timeout_s", s.joystick_timeout_s, Range::closed(0.05, 10.0));
  node.read("map_timeout_s", s.map_timeout_s, Range::closed(0.05, 10.0));
  node.read("degenerate_updates_to_brake", s.degenerate_updates_to_brake, 1, 1000);
  std::string localization = toString(s.localization);
  node.read("localization", localization, {"lio", "external"});
  s.localization = localization == "lio" ? Localization::Lio : Localization::External;
  if (auto takeoff = node.optionalChild("takeoff")) s.takeoff = TakeoffSettings::fromYaml(*takeoff);
  return s;
}

NavConfig NavConfig::load(const std::filesystem::path& dir) {
  NavConfig c;
  c.settings = loadConfigFile<NavSettings>(dir / "nav.yaml");
  c.lio = loadConfigFile<lio::LioConfig>(dir / "lio.yaml");
  c.map = loadConfigFile<mapping::MapConfig>(dir / "map.yaml");
  c.planner = loadConfigFile<planning::PlannerConfig>(dir / "planner.yaml");
  c.controller = loadConfigFile<control::ControllerConfig>(dir / "control.yaml");
  return c;
}

void NavConfig::setInflationRadii(double d0, std::optional<double> r_unk) {
  mapping::MapConfig candidate = map;
  candidate.inflation.r_occ = d0;
  candidate.inflation.r_unk = r_unk.value_or(d0);
  if (const auto violation = candidate.check()) {
    throw ConfigError(fmt::format("inflation radii r_occ = {} m, r_unk = {} m: map.yaml key '{}': {}", d0,
                                  candidate.inflation.r_unk, violation->key, violation->what));
  }
  map = candidate;
}

}  // namespace slopenav::nav
