#include "slopenav/msgs/mid360_pattern.hpp"

#include <cmath>

namespace slopenav::msgs {

namespace {

// Fractional part of rate * t, computed from the integer nanoseconds so that precision does not
// degrade over a long flight.
double phaseOf(double rate_hz, TimeNs t) {
  const TimeNs whole = t / kNsPerSecond;
  const TimeNs rest = t % kNsPerSecond;
  const double cycles = rate_hz * static_cast<double>(whole) + rate_hz * static_cast<double>(rest) * 1e-9;
  return cycles - std::floor(cycles);
}

}  // namespace

Mid360PatternConfig Mid360PatternConfig::fromYaml(const ConfigNode& node) {
  Mid360PatternConfig c;
  node.read("lines", c.lines, 1, 64);
  node.read("points_per_second", c.points_per_second, Range::closed(1e3, 2e6));
  node.read("spin_rate_hz", c.spin_rate_hz, Range::closed(1.0, 1000.0));
  node.read("nod_rate_hz", c.nod_rate_hz, Range::closed(0.1, 10000.0));
  node.readDegrees("elevation_min_deg", c.elevation_min, Range::closed(-90.0, 90.0));
  node.readDegrees("elevation_max_deg", c.elevation_max, Range::closed(-90.0, 90.0));
  node.readDegrees("line_spacing_deg", c.line_spacing, Range::closed(0.0, 10.0));
  if (c.elevation_max - (c.lines - 1) * c.line_spacing <= c.elevation_min) {
    node.fail("elevation_max_deg", "the band must be wider than the fan of lines (elevation_max_deg - "
                                   "(lines - 1) * line_spacing_deg > elevation_min_deg)");
  }
  return c;
}

Mid360Pattern::Mid360Pattern(const Mid360PatternConfig& config)
    : config_(config), firing_period_ns_(fromSeconds(1.0 / config.points_per_second)) {}

std::uint64_t Mid360Pattern::firstFiringAtOrAfter(TimeNs t) const {
  if (t <= 0) return 0;
  return static_cast<std::uint64_t>((t + firing_period_ns_ - 1) / firing_period_ns_);
}

double Mid360Pattern::azimuth(TimeNs t) const { return 2.0 * kPi * phaseOf(config_.spin_rate_hz, t); }

double Mid360Pattern::elevation(TimeNs t, int line) const {
  // A triangle wave sweeps the fan's lowest line uniformly over the band not covered by the fan.
  const double u = phaseOf(config_.nod_rate_hz, t);
  const double sweep = 1.0 - std::fabs(2.0 * u - 1.0);
  const double fan = (config_.lines - 1) * config_.line_spacing;
  const double span = config_.elevation_max - config_.elevation_min - fan;
  return config_.elevation_min + span * sweep + line * config_.line_spacing;
}

Vec3 Mid360Pattern::direction(TimeNs t, int line) const {
  const double az = azimuth(t);
  const double el = elevation(t, line);
  const double c = std::cos(el);
  return {c * std::cos(az), c * std::sin(az), std::sin(el)};
}

}  // namespace slopenav::msgs
