#pragma once
// What flies the simulated drone between the pilot's sticks and the autopilot: our navigation
// stack, or a baseline assistant emulating a commercial drone. The closed-loop runner feeds it
// the drone's sensor outputs and applies its commands.

#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include "slopenav/eval/truth_registration.hpp"
#include "slopenav/eval/voxel_cloud.hpp"
#include "slopenav/nav/navigation_stack.hpp"
#include "slopenav/sim/simulator.hpp"

namespace slopenav::eval {

class Assistant {
 public:
  virtual ~Assistant() = default;
  virtual std::string name() const = 0;
  /// One physics step's sensor outputs. `sim` is given for assistants that emulate a drone
  /// with different sensors (a baseline's depth cameras), and for the evaluation switches of
  /// ours (truth odometry, latency); our stack itself reads only `outputs`.
  virtual void onOutputs(const sim::SensorOutputs& outputs, const sim::Simulator& sim) = 0;
  virtual std::optional<nav::NavCommand> tick(TimeNs now) = 0;
  /// How long the last command takes to reach the autopilot after its tick (0: at once).
  virtual TimeNs commandLatency() const { return 0; }
  /// The odometry the assistant flies with, if it estimates one (for the LIO's ATE).
  virtual std::optional<msgs::Odometry> odometry() const { return std::nullopt; }
  /// The point cloud it mapped, if any (for the report's 3D view).
  virtual std::span<const Vec3f> mappedPoints() const { return {}; }
};

/// The evaluation switches of a flight with our stack. Neither is something a drone has: they
/// belong to the experiment, not to the stack.
struct NavAssistantOptions {
  /// Fly with the simulator's truth as odometry and truth-registered frames (the stack's
  /// localization set to external), to isolate faults. Every output it touches says so
  /// (odometry source "ground_truth").
  bool ground_truth_odometry = false;
  /// Make the stack's compute time part of the experiment: each LiDAR frame reaches the stack
  /// after the previous frame's measured LIO + map time, and each command reaches the autopilot
  /// after its MPC tick's measured time. (The frontend's few milliseconds, under one MPC period,
  /// are not delayed.) Results then depend on the machine and are not bit-reproducible.
  bool inject_latency = false;
  double cloud_voxel = 0.1;  ///< m, the recorded registered cloud's voxel
};

/// Our stack: LIO + mapping + planning + control, fed only with the drone's sensors (and the
/// truth only when the ground-truth-odometry switch is on). It also accumulates the registered
/// point cloud of the flight (the clouds the stack maps, at `cloud_voxel` resolution).
class NavAssistant final : public Assistant {
 public:
  NavAssistant(nav::NavConfig config, std::shared_ptr<const msgs::BeamPattern> pattern,
               const NavAssistantOptions& options = {});
  std::string name() const override { return "slopenav"; }
  void onOutputs(const sim::SensorOutputs& outputs, const sim::Simulator& sim) override;
  std::optional<nav::NavCommand> tick(TimeNs now) override { return stack_.tick(now); }
  TimeNs commandLatency() const override;
  std::optional<msgs::Odometry> odometry() const override { return stack_.odometry(); }
  std::span<const Vec3f> mappedPoints() const override { return cloud_.points(); }

  const NavAssistantOptions& options() const { return options_; }
  nav::NavigationStack& stack() { return stack_; }
  const nav::NavigationStack& stack() const { return stack_; }
  const VoxelCloud& registeredCloud() const { return cloud_; }

 private:
  static nav::NavConfig localizedFor(nav::NavConfig config, const NavAssistantOptions& options);
  void deliverDueFrames(TimeNs now);

  NavAssistantOptions options_;
  nav::NavigationStack stack_;
  TruthRegistration truth_registration_;
  /// LiDAR frames on their way to the stack (latency injection), with their delivery time.
  std::deque<std::pair<TimeNs, msgs::LidarFrame>> frames_in_flight_;
  VoxelCloud cloud_;
};

}  // namespace slopenav::eval
