#include "slopenav/msgs/mid360_pattern.hpp"

#include <array>
#include <cmath>
#include <cstdint>

namespace slopenav::msgs {

namespace {

// Fractional part of rate * t, computed from the integer nanoseconds so that precision does not
// degrade over a long flight.
double phaseOf(double rate_hz, TimeNs t) {
  const TimeNs whole = t / kNsPerSecond;
  const TimeNs rest = t % kNsPerSecond;
  const double cycles = rate_hz * static_cast<double>(whole) + rate_hz * static_cast<double>(rest) * 1e-9;
  // cycles - floor(cycles), by truncation (no call into libm): the same value for every sign.
  const double fraction = cycles - static_cast<double>(static_cast<std::int64_t>(cycles));
  return fraction < 0.0 ? fraction + 1.0 : fraction;
}

// sin and cos of 2 pi * turns, to within a few 1e-16, without calling libm (the pattern's
// direction is computed for every one of the 200,000 firings per second, by the simulator and by
// every consumer that recovers an invalid return's beam). A table of kTableSize angles over one
// turn gives the nearest angle a; the rest d, |d| <= pi / kTableSize = 3.1e-3 rad, goes through
// the angle-addition formulas with Taylor series of sin d and cos d whose first omitted terms
// (d^7 / 5040 and d^6 / 720) are below 2e-18.
constexpr int kTableSize = 1024;

struct SinCos {
  double sin, cos;
};

struct SinCosTable {
  std::array<SinCos, kTableSize> entries;
  SinCosTable() {
    for (int i = 0; i < kTableSize; ++i) {
      const double a = 2.0 * kPi * i / kTableSize;
      entries[static_cast<std::size_t>(i)] = {std::sin(a), std::cos(a)};
    }
  }
};

SinCos sinCosOfTurns(double turns) {
  static const SinCosTable table;  // a constant, computed once
  const double scaled = turns * kTableSize;
  // Round to the nearest entry (half away from zero) by truncation, without a call into libm.
  const auto nearest = static_cast<std::int64_t>(scaled + (scaled >= 0.0 ? 0.5 : -0.5));
  const double d = (scaled - static_cast<double>(nearest)) * (2.0 * kPi / kTableSize);
  const auto index = static_cast<std::size_t>(nearest & (kTableSize - 1));
  const SinCos& a = table.entries[index];
  // Horner forms with constant coefficients: the compiler keeps a division by a constant as a
  // division (exact rounding), and three chained divisions were a third of this function's time.
  const double d2 = d * d;
  const double sin_d = d * (1.0 + d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0)));
  const double cos_d = 1.0 + d2 * (-0.5 + d2 * (1.0 / 24.0));
  return {a.sin * cos_d + a.cos * sin_d, a.cos * cos_d - a.sin * sin_d};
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
    node.fail("elevation_max_deg",
              "the band must be wider than the fan of lines (elevation_max_deg - "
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
  // The same as {cos el cos az, cos el sin az, sin el} from azimuth() and elevation(), to 1e-15.
  const SinCos az = sinCosOfTurns(phaseOf(config_.spin_rate_hz, t));
  const SinCos el = sinCosOfTurns(elevation(t, line) / (2.0 * kPi));
  return {el.cos * az.cos, el.cos * az.sin, el.sin};
}

}  // namespace slopenav::msgs
