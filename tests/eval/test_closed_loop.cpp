#include <gtest/gtest.h>

#include "sim_fixture.hpp"
#include "slopenav/eval/closed_loop.hpp"

using namespace slopenav;

namespace {

// An assistant that holds the drone level at the hover throttle, 100 times a second.
class LevelHoverAssistant final : public eval::Assistant {
 public:
  explicit LevelHoverAssistant(double hover_throttle) : hover_throttle_(hover_throttle) {}
  std::string name() const override { return "level_hover"; }
  void onOutputs(const sim::SensorOutputs&, const sim::Simulator&) override {}
  std::optional<nav::NavCommand> tick(TimeNs now) override {
    if (now < next_) return std::nullopt;
    next_ = now + periodOf(100.0);
    nav::NavCommand c;
    c.command.stamp = now;
    c.command.throttle = hover_throttle_;
    return c;
  }

 private:
  double hover_throttle_;
  TimeNs next_ = 0;
};

// The rope scenario's pilot asks for the left (along +y, away from the rope) from 1 s to 4 s.
eval::FlightRecord flyWith(const std::string& switches) {
  std::string yaml = sim::fixture::kRopeScenario;
  yaml += "  segments: [{start_s: 1, duration_s: 3, forward: 0, left: 0.6, up: 0, yaw: 0}]\n" + switches;
  const sim::Scenario scenario = sim::fixture::scenarioFromText("eval_mode_switch", yaml);
  const sim::SimulatorConfig config = sim::SimulatorConfig::load(sim::fixture::configDir());
  sim::Simulator sim(scenario, config, 1);
  LevelHoverAssistant assistant(config.vehicle.vehicle.quadrotor.hoverThrottle());
  eval::RunSettings settings;
  settings.duration = fromSeconds(4.0);
  return eval::flyClosedLoop(sim, assistant, settings);
}

double lateralAt(const eval::FlightRecord& r, double t) {
  for (const auto& s : r.series)
    if (s.t >= t - 1e-9) return s.position.y();
  return r.series.back().position.y();
}

}  // namespace

TEST(ClosedLoop, ThePilotsManualSwitchHandsTheSticksToTheAutopilotAndBack) {
  // Assisted throughout: the assistant holds the drone whatever the sticks say.
  const eval::FlightRecord assisted = flyWith("");
  EXPECT_LT(std::abs(lateralAt(assisted, 4.0)), 0.05);
  for (const auto& s : assisted.series) EXPECT_FALSE(s.pilot_manual);

  // Manual from 1.5 s to 3 s: the sticks fly the drone to the left, through the manual mode.
  const eval::FlightRecord flipped =
      flyWith("  switches: [{at_s: 1.5, mode: manual}, {at_s: 3, mode: assisted}]\n");
  EXPECT_LT(std::abs(lateralAt(flipped, 1.5)), 0.05);
  EXPECT_GT(lateralAt(flipped, 3.0) - lateralAt(flipped, 1.5), 0.3);
  for (const auto& s : flipped.series) {
    // The transmitter's 10 Hz ticks carry the flip; the series samples at 10 Hz too.
    EXPECT_EQ(s.pilot_manual, s.t > 1.5 + 1e-9 && s.t <= 3.0 + 1e-9) << s.t;
  }
  // Back in assisted, the assistant's level hover flies again: the drone no longer accelerates
  // to the left (it coasts, as a level hover does not brake).
  const double v3 = (lateralAt(flipped, 3.3) - lateralAt(flipped, 3.2)) / 0.1;
  const double v4 = (lateralAt(flipped, 3.9) - lateralAt(flipped, 3.8)) / 0.1;
  EXPECT_LT(v4, v3 + 0.05);
}
