#include "slopenav/sim/unassisted_flight.hpp"

namespace slopenav::sim {

void flyUnassisted(Simulator& sim, TimeNs duration, double control_rate_hz, const StepObserver& observe) {
  vehicle::ManualFlightController controller(sim.config().vehicle.vehicle.manual_flight);
  const TimeNs period = periodOf(control_rate_hz);
  const TimeNs end = sim.now() + duration;
  TimeNs next_control = sim.now();
  msgs::JoystickCommand sticks;
  sticks.stamp = sim.now();
  while (sim.now() < end && !sim.finished()) {
    if (sim.now() >= next_control) {
      sim.setCommand(controller.update(sim.now(), sim.truthOdometry(), sticks));
      next_control += period;
    }
    sim.step();
    const SensorOutputs out = sim.takeOutputs();
    if (out.joystick) sticks = *out.joystick;
    if (observe) observe(sim, out);
  }
}

}  // namespace slopenav::sim
