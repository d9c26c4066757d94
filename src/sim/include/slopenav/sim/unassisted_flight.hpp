#pragma once
// The unassisted flight mode: the pilot's sticks fly the simulated drone through the vehicle's
// manual controller (sticks -> velocity -> body rates), with no obstacle avoidance and the
// true state as feedback. It lets the simulator be flown and recorded on its own.

#include <functional>

#include "slopenav/sim/simulator.hpp"
#include "slopenav/vehicle/manual_flight_controller.hpp"

namespace slopenav::sim {

/// Called after every physics step with what the sensors produced (e.g. to record them).
using StepObserver = std::function<void(const Simulator&, const SensorOutputs&)>;

/// Flies until `duration` has passed or the simulator finishes; the manual controller runs at
/// `control_rate_hz`.
void flyUnassisted(Simulator& sim, TimeNs duration, double control_rate_hz, const StepObserver& observe);

}  // namespace slopenav::sim
