#include "slopenav/eval/closed_loop.hpp"

#include <cmath>
#include <deque>

#include "slopenav/vehicle/manual_flight_controller.hpp"

namespace slopenav::eval {

namespace {

// Does the drone's body fit 2 m along the stick's direction? Body-sized spheres along the way
// against the true scene (nets and foliage solid): the "clear corridor" of the commercial-drone
// comparison.
bool directionClear(const sim::Simulator& sim, const Vec3& direction) {
  const double speed = direction.norm();
  if (speed < 1e-6) return false;
  const double r = sim.config().vehicle.vehicle.quadrotor.size();
  std::vector<Sphere> along;
  for (double s = 0.25; s <= 2.0 + 1e-9; s += 0.25)
    along.push_back({sim.truthState().position + direction * (s / speed), r});
  return sim.scene().bodyClearance(along, sim.now(), 1.0).clearance > 0.0;
}

}  // namespace

FlightRecord flyClosedLoop(sim::Simulator& sim, Assistant& assistant, const RunSettings& settings,
                           const ProgressCallback& progress) {
  FlightRecord record;
  record.assistant = assistant.name();
  record.waypoints_total = sim.scenario().pilot.waypoints.size();
  const TimeNs duration = settings.duration > 0 ? settings.duration : fromSeconds(sim.scenario().duration_s);
  const TimeNs end = sim.now() + duration;
  const TimeNs series_period = periodOf(settings.series_rate_hz);
  const TimeNs imu_period = periodOf(sim.config().vehicle.imu.rate_hz);
  const double start_charge = sim.battery().stateOfCharge();
  const planning::JoystickMapping sticks(settings.stick_mapping);

  std::deque<std::pair<TimeNs, nav::NavCommand>> in_flight;  // commands on their way to the autopilot
  vehicle::ManualFlightController manual(sim.config().vehicle.vehicle.manual_flight);
  const TimeNs manual_period = periodOf(settings.manual_control_rate_hz);
  TimeNs next_manual = sim.now();
  msgs::JoystickCommand joystick;
  nav::NavCommand last_command;
  TimeNs next_series = sim.now();
  TimeNs next_progress = sim.now() + kNsPerSecond;
  Vec3 previous_position = sim.truthState().position;

  while (sim.now() < end && !sim.finished()) {
    // Truth at the IMU's sample times, to pair with the odometry the assistant derives from them.
    const bool imu_time = sim.now() % imu_period == 0;
    const msgs::Odometry truth_before = sim.truthOdometry();
    sim.step();
    const sim::SensorOutputs outputs = sim.takeOutputs();
    if (outputs.joystick) joystick = *outputs.joystick;
    assistant.onOutputs(outputs, sim);
    if (imu_time) {
      const StampedPose truth{truth_before.stamp, {truth_before.position, truth_before.orientation}};
      record.truth_trajectory.push_back(truth);
      const auto odometry = assistant.odometry();
      if (odometry && odometry->stamp == truth_before.stamp) {
        record.estimated_trajectory.push_back({odometry->stamp, {odometry->position, odometry->orientation}});
        record.truth_at_estimates.push_back(truth);
      }
    }

    const TimeNs now = sim.now();
    if (auto command = assistant.tick(now))
      in_flight.emplace_back(now + assistant.commandLatency(), *command);
    const bool pilot_manual = joystick.mode == msgs::FlightMode::Manual;
    while (!in_flight.empty() && in_flight.front().first <= now) {
      if (!pilot_manual) {
        last_command = in_flight.front().second;
        sim.setCommand(last_command.command);
      }
      in_flight.pop_front();
    }
    if (pilot_manual && now >= next_manual) {
      sim.setCommand(manual.update(now, sim.truthOdometry(), joystick));
      next_manual = now + manual_period;
    }

    const auto& state = sim.truthState();
    record.trajectory_length += (state.position - previous_position).norm();
    previous_position = state.position;
    record.max_speed = std::max(record.max_speed, state.velocity.norm());
    const sim::ProximityTruth& proximity = sim.proximity();
    // Standing on the ground and climbing off it are not flying close to an obstacle.
    if (sim.airborne()) {
      if (record.airborne_at_s < 0.0) record.airborne_at_s = toSeconds(now);
      record.min_clearance = std::min(record.min_clearance, proximity.body_clearance);
      record.min_centre_distance = std::min(record.min_centre_distance, proximity.centre_distance);
    }

    if (now >= next_series) {
      next_series += series_period;
      SeriesSample s;
      s.t = toSeconds(now);
      s.position = state.position;
      s.velocity = state.velocity;
      s.d_min = proximity.centre_distance;
      s.clearance = proximity.body_clearance;
      const planning::LocalGoal goal = sticks.map(joystick, state.position, yawOf(state.orientation));
      s.stick_velocity = goal.valid()
                             ? (yawRotation(yawOf(state.orientation)) * goal.velocity_yaw_frame).eval()
                             : Vec3::Zero().eval();
      s.commanded_direction_clear = directionClear(sim, s.stick_velocity);
      s.battery_percent = 100.0 * sim.battery().stateOfCharge();
      s.led = sim.led();
      s.pilot_manual = pilot_manual;
      s.mode = last_command.mode;
      s.cause = last_command.cause;
      record.series.push_back(s);
    }
    if (progress && now >= next_progress) {
      next_progress += kNsPerSecond;
      progress(sim);
    }
  }
  record.contacts = sim.contacts();
  record.flight_time_s = toSeconds(sim.now());
  record.battery_used_percent = 100.0 * (start_charge - sim.battery().stateOfCharge());
  record.waypoints_reached = std::min(sim.pilot().waypointIndex(), record.waypoints_total);
  return record;
}

}  // namespace slopenav::eval
