#pragma once
// The 6S 5300 mAh LiPo battery and the paper's LED array (the `battery` section of
// config/vehicle.yaml).
//
// Electrical power = sum over rotors of the ideal momentum-theory power T^1.5 / sqrt(2 rho A)
// divided by a lumped propulsive efficiency, plus the avionics. The pack's open-circuit voltage
// follows a LiPo curve of the state of charge; the current that delivers the power through the
// internal resistance drains the charge. The efficiency is calibrated so that hovering the
// 2.1 kg drone lasts about 12 minutes from 100 % to 0 % (the paper's flight time).
//
// LEDs (paper): green above 40 %, red from 25 % to 40 %, flashing red below 25 %. The LED state
// is a pure function of the time and the charge.

#include <cstdint>

#include "slopenav/common/config.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/vehicle/quadrotor_params.hpp"

namespace slopenav::vehicle {

struct BatteryParams {
  int cells = 6;
  double capacity_mah = 5300.0;
  double internal_resistance_ohm = 0.02;  ///< whole pack and wiring
  double initial_charge = 1.0;            ///< state of charge at start, [0, 1]
  double avionics_power_w = 50.0;         ///< computer, LiDAR, FPV link, flight controller
  double propulsive_efficiency = 0.35;    ///< electrical to ideal induced power (calibrated)
  double air_density_kg_m3 = 1.225;
  double green_above = 0.40;    ///< LED green when charge > this
  double red_from = 0.25;       ///< LED red when charge in [red_from, green_above]
  double flash_period_s = 0.5;  ///< flashing red below red_from: on half the period

  static BatteryParams fromYaml(const ConfigNode& node);
};

enum class LedColor : std::uint8_t { Off, Green, Red };

struct LedState {
  LedColor color = LedColor::Green;  ///< what the LEDs show at that instant
  bool flashing = false;             ///< the low-battery flashing mode is on
};

/// The LED state for a charge in [0, 1] at time t: a pure function.
LedState ledStateFor(double state_of_charge, TimeNs t, const BatteryParams& params);

class Battery {
 public:
  Battery(const BatteryParams& params, const QuadrotorParams& vehicle);

  /// Drains the battery for dt_s seconds with the rotors producing `rotor_thrust` (N each).
  void step(double dt_s, const MotorArray& rotor_thrust);

  double stateOfCharge() const { return state_of_charge_; }
  /// Terminal voltage under the last load, V.
  double voltage() const { return voltage_; }
  double current() const { return current_; }  ///< A
  double power() const { return power_; }      ///< W, electrical
  bool depleted() const { return state_of_charge_ <= 0.0; }
  /// Steps in which the requested power exceeded what the pack can deliver (brown-out).
  std::uint64_t brownoutSteps() const { return brownout_steps_; }
  LedState led(TimeNs t) const { return ledStateFor(state_of_charge_, t, params_); }

  /// Electrical power (W) for rotor thrusts, by momentum theory.
  double electricalPower(const MotorArray& rotor_thrust) const;
  /// Open-circuit pack voltage at a state of charge, V.
  double openCircuitVoltage(double state_of_charge) const;

 private:
  BatteryParams params_;
  double induced_power_factor_;  // 1 / sqrt(2 rho A)
  double capacity_coulomb_;
  double state_of_charge_;
  double voltage_;
  double current_ = 0.0;
  double power_ = 0.0;
  std::uint64_t brownout_steps_ = 0;
};

}  // namespace slopenav::vehicle
