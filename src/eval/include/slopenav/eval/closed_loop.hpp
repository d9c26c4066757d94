#pragma once
// The closed-loop runner: the simulator and an assistant on one clock, deterministic (unless
// the assistant injects its measured compute time as latency).
//
// The pilot's mode switch is the autopilot's, as on the real drone: in `manual` the sticks fly
// the drone through the autopilot's own manual mode (sticks -> velocity -> body rates, at
// `manual_control_rate_hz`) and the assistant's commands are dropped, while it goes on seeing
// the sensors; back in `assisted` its commands fly the drone again.

#include <functional>

#include "slopenav/eval/assistant.hpp"
#include "slopenav/eval/flight_record.hpp"
#include "slopenav/planning/joystick_mapping.hpp"

namespace slopenav::eval {

struct RunSettings {
  TimeNs duration = 0;           ///< 0: the scenario's duration
  double series_rate_hz = 10.0;  ///< report time series
  /// How the pilot's sticks are read as a velocity, for the stick-following metric (the same
  /// mapping as our planner's, so the metric measures what the pilot asked for).
  planning::JoystickMappingParams stick_mapping;
  double manual_control_rate_hz = 100.0;  ///< the autopilot's manual mode, when the pilot selects it
};

/// Called every simulated second with the simulator (for a progress line).
using ProgressCallback = std::function<void(const sim::Simulator&)>;

FlightRecord flyClosedLoop(sim::Simulator& sim, Assistant& assistant, const RunSettings& settings,
                           const ProgressCallback& progress = {});

}  // namespace slopenav::eval
