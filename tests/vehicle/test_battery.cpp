#include <gtest/gtest.h>

#include <cmath>

#include "slopenav/vehicle/battery.hpp"
#include "strict_load.hpp"

namespace slopenav::vehicle {
namespace {

// Seconds until empty with every rotor at `thrust_each`, stepping at 10 ms.
double enduranceSeconds(const Battery& start, double thrust_each) {
  Battery battery = start;
  const MotorArray thrust{thrust_each, thrust_each, thrust_each, thrust_each};
  double t = 0.0;
  while (!battery.depleted() && t < 7200.0) {
    battery.step(0.01, thrust);
    t += 0.01;
  }
  return t;
}

TEST(Battery, HoverLastsTwelveMinutes) {
  const QuadrotorParams vehicle;
  const Battery battery(BatteryParams{}, vehicle);
  const double minutes = enduranceSeconds(battery, vehicle.mass_kg * kGravity / kMotorCount) / 60.0;
  EXPECT_NEAR(minutes, 12.0, 1.2);  // the paper's 12 minutes, +/- 10 %
}

TEST(Battery, FullPackIs25VoltsAndSagsUnderLoad) {
  const QuadrotorParams vehicle;
  Battery battery(BatteryParams{}, vehicle);
  EXPECT_NEAR(battery.voltage(), 25.2, 1e-9);
  const double hover = vehicle.mass_kg * kGravity / kMotorCount;
  battery.step(0.01, {hover, hover, hover, hover});
  EXPECT_LT(battery.voltage(), 25.2);
  EXPECT_GT(battery.voltage(), 24.0);
  EXPECT_NEAR(battery.voltage() * battery.current(), battery.power(), 1e-6);
  // Hover power is the momentum-theory power over the efficiency plus the avionics.
  const double ideal = kMotorCount * std::pow(hover, 1.5) / std::sqrt(2.0 * 1.225 * vehicle.rotorDiscArea());
  EXPECT_NEAR(battery.power(), ideal / 0.35 + 50.0, 1e-6);
}

TEST(Battery, MoreThrustDrainsFasterAndVoltageFallsWithCharge) {
  const QuadrotorParams vehicle;
  const Battery battery(BatteryParams{}, vehicle);
  const double hover = vehicle.mass_kg * kGravity / kMotorCount;
  EXPECT_LT(enduranceSeconds(battery, 1.5 * hover), enduranceSeconds(battery, hover));
  double previous = battery.openCircuitVoltage(1.0);
  for (int k = 99; k >= 0; --k) {
    const double v = battery.openCircuitVoltage(k / 100.0);
    EXPECT_LT(v, previous);
    previous = v;
  }
  EXPECT_NEAR(battery.openCircuitVoltage(0.0), 6 * 3.30, 1e-9);
}

TEST(Battery, LedThresholds) {
  const BatteryParams p;
  EXPECT_EQ(ledStateFor(1.0, 0, p).color, LedColor::Green);
  EXPECT_EQ(ledStateFor(0.41, 0, p).color, LedColor::Green);
  EXPECT_EQ(ledStateFor(0.40, 0, p).color, LedColor::Red);
  EXPECT_FALSE(ledStateFor(0.40, 0, p).flashing);
  EXPECT_EQ(ledStateFor(0.30, 0, p).color, LedColor::Red);
  EXPECT_EQ(ledStateFor(0.25, 0, p).color, LedColor::Red);
  EXPECT_FALSE(ledStateFor(0.25, fromSeconds(0.3), p).flashing);
  EXPECT_TRUE(ledStateFor(0.249, 0, p).flashing);
  EXPECT_TRUE(ledStateFor(0.0, 0, p).flashing);
}

TEST(Battery, LowBatteryFlashesRedAtTheConfiguredPeriod) {
  const BatteryParams p;  // 0.5 s period: red for 0.25 s, off for 0.25 s
  int red = 0, off = 0, transitions = 0;
  LedColor previous = ledStateFor(0.2, 0, p).color;
  for (TimeNs t = 0; t < fromSeconds(10.0); t += 1'000'000) {
    const LedColor c = ledStateFor(0.2, t, p).color;
    (c == LedColor::Red ? red : off) += 1;
    EXPECT_NE(c, LedColor::Green);
    transitions += c != previous;
    previous = c;
  }
  EXPECT_EQ(red, off);
  EXPECT_EQ(transitions, 39);  // 20 periods, 2 changes each, minus the start
  EXPECT_EQ(ledStateFor(0.2, fromSeconds(0.1), p).color, LedColor::Red);
  EXPECT_EQ(ledStateFor(0.2, fromSeconds(0.3), p).color, LedColor::Off);
}

TEST(Battery, LedFollowsTheChargeDuringAFlight) {
  const QuadrotorParams vehicle;
  Battery battery(BatteryParams{}, vehicle);
  const double hover = vehicle.mass_kg * kGravity / kMotorCount;
  double t = 0.0, green_until = 0.0, flashing_from = -1.0;
  while (!battery.depleted()) {
    battery.step(0.1, {hover, hover, hover, hover});
    t += 0.1;
    const LedState led = battery.led(fromSeconds(t));
    if (led.color == LedColor::Green) green_until = t;
    if (led.flashing && flashing_from < 0.0) flashing_from = t;
  }
  // Linear-ish in time: green for about 60 % of the flight, flashing for the last ~25 %.
  EXPECT_NEAR(green_until / t, 0.6, 0.05);
  EXPECT_NEAR(flashing_from / t, 0.75, 0.05);
}

TEST(BatteryParams, ConfigErrors) {
  const auto load = [](const std::string& text) { testing::loadStrict<BatteryParams>(text, "vehicle.yaml"); };
  EXPECT_THROW(load("capacity_mah: 0"), ConfigError);
  EXPECT_THROW(load("cells: 6.5"), ConfigError);
  EXPECT_THROW(load("initial_charge: 1.2"), ConfigError);
  EXPECT_THROW(load("red_from: 0.5"), ConfigError);  // above green_above
  EXPECT_THROW(load("capacity: 5300"), ConfigError);
}

}  // namespace
}  // namespace slopenav::vehicle
