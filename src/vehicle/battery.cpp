#include "slopenav/vehicle/battery.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace slopenav::vehicle {

BatteryParams BatteryParams::fromYaml(const ConfigNode& node) {
  BatteryParams p;
  node.read("cells", p.cells, 1, 14);
  node.read("capacity_mah", p.capacity_mah, Range{0.0, 100000.0, true, false});
  node.read("internal_resistance_ohm", p.internal_resistance_ohm, Range::closed(0.0, 1.0));
  node.read("initial_charge", p.initial_charge, Range::closed(0.0, 1.0));
  node.read("avionics_power_w", p.avionics_power_w, Range::closed(0.0, 2000.0));
  node.read("propulsive_efficiency", p.propulsive_efficiency, Range{0.0, 1.0, true, false});
  node.read("air_density_kg_m3", p.air_density_kg_m3, Range::closed(0.5, 1.5));
  node.read("green_above", p.green_above, Range::closed(0.0, 1.0));
  node.read("red_from", p.red_from, Range::closed(0.0, 1.0));
  node.read("flash_period_s", p.flash_period_s, Range{0.0, 10.0, true, false});
  if (p.red_from > p.green_above) node.fail("red_from", "must not exceed green_above");
  return p;
}

LedState ledStateFor(double state_of_charge, TimeNs t, const BatteryParams& params) {
  if (state_of_charge > params.green_above) return {LedColor::Green, false};
  if (state_of_charge >= params.red_from) return {LedColor::Red, false};
  const TimeNs period = fromSeconds(params.flash_period_s);
  TimeNs phase = t % period;
  if (phase < 0) phase += period;
  return {phase < period / 2 ? LedColor::Red : LedColor::Off, true};
}

namespace {
// Open-circuit voltage of one LiPo cell at 0, 10, ..., 100 % charge (typical resting curve).
constexpr std::array<double, 11> kCellVoltage = {3.30, 3.60, 3.68, 3.73, 3.76, 3.79,
                                                 3.83, 3.88, 3.95, 4.05, 4.20};
}  // namespace

Battery::Battery(const BatteryParams& params, const QuadrotorParams& vehicle)
    : params_(params),
      induced_power_factor_(1.0 / std::sqrt(2.0 * params.air_density_kg_m3 * vehicle.rotorDiscArea())),
      capacity_coulomb_(params.capacity_mah * 3.6),
      state_of_charge_(params.initial_charge),
      voltage_(openCircuitVoltage(params.initial_charge)) {}

double Battery::openCircuitVoltage(double state_of_charge) const {
  const double s = std::clamp(state_of_charge, 0.0, 1.0) * 10.0;
  const int i = std::min(static_cast<int>(s), 9);
  const double f = s - i;
  return params_.cells * (kCellVoltage[i] + f * (kCellVoltage[i + 1] - kCellVoltage[i]));
}

double Battery::electricalPower(const MotorArray& rotor_thrust) const {
  double induced = 0.0;
  for (double thrust : rotor_thrust) {
    const double t = std::max(0.0, thrust);
    induced += t * std::sqrt(t) * induced_power_factor_;
  }
  return induced / params_.propulsive_efficiency + params_.avionics_power_w;
}

void Battery::step(double dt_s, const MotorArray& rotor_thrust) {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s)) throw std::invalid_argument("Battery::step: dt must be >= 0");
  for (double t : rotor_thrust) {
    if (!std::isfinite(t)) throw std::invalid_argument("Battery::step: non-finite thrust");
  }
  const double v_oc = openCircuitVoltage(state_of_charge_);
  power_ = depleted() ? 0.0 : electricalPower(rotor_thrust);
  const double r = params_.internal_resistance_ohm;
  // P = (V_oc - I R) I: the smaller root is the operating point; past the pack's maximum
  // power V_oc^2 / 4R the pack delivers that maximum (a brown-out).
  if (r <= 0.0) {
    current_ = power_ / v_oc;
  } else {
    const double discriminant = v_oc * v_oc - 4.0 * r * power_;
    if (discriminant < 0.0) ++brownout_steps_;
    current_ = (v_oc - std::sqrt(std::max(0.0, discriminant))) / (2.0 * r);
  }
  voltage_ = v_oc - current_ * r;
  state_of_charge_ = std::max(0.0, state_of_charge_ - current_ * dt_s / capacity_coulomb_);
}

}  // namespace slopenav::vehicle
