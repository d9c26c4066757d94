#pragma once
// What flies the simulated drone between the pilot's sticks and the autopilot: our navigation
// stack, or a baseline assistant emulating a commercial drone. The closed-loop runner feeds it
// the drone's sensor outputs and applies its commands.

#include <optional>
#include <span>
#include <string>

#include "slopenav/eval/voxel_cloud.hpp"
#include "slopenav/nav/navigation_stack.hpp"
#include "slopenav/sim/simulator.hpp"

namespace slopenav::eval {

class Assistant {
 public:
  virtual ~Assistant() = default;
  virtual std::string name() const = 0;
  /// One physics step's sensor outputs. `sim` is given for assistants that emulate a drone
  /// with different sensors (a baseline's depth cameras); ours reads only `outputs`.
  virtual void onOutputs(const sim::SensorOutputs& outputs, const sim::Simulator& sim) = 0;
  virtual std::optional<nav::NavCommand> tick(TimeNs now) = 0;
  /// The odometry the assistant flies with, if it estimates one (for the LIO's ATE).
  virtual std::optional<msgs::Odometry> odometry() const { return std::nullopt; }
  /// The point cloud it mapped, if any (for the report's 3D view).
  virtual std::span<const Vec3f> mappedPoints() const { return {}; }
};

/// Our stack: LIO + mapping + planning + control, fed only with the drone's sensors (and the
/// truth only when its ground-truth-odometry switch is on). It also accumulates the registered
/// point cloud of the flight (the clouds the LIO registers, at `cloud_voxel` resolution).
class NavAssistant final : public Assistant {
 public:
  explicit NavAssistant(const nav::NavConfig& config, double cloud_voxel = 0.1)
      : stack_(config), cloud_(cloud_voxel) {}
  std::string name() const override { return "slopenav"; }
  void onOutputs(const sim::SensorOutputs& outputs, const sim::Simulator& sim) override;
  std::optional<nav::NavCommand> tick(TimeNs now) override { return stack_.tick(now); }
  std::optional<msgs::Odometry> odometry() const override { return stack_.odometry(); }
  std::span<const Vec3f> mappedPoints() const override { return cloud_.points(); }

  nav::NavigationStack& stack() { return stack_; }
  const nav::NavigationStack& stack() const { return stack_; }
  const VoxelCloud& registeredCloud() const { return cloud_; }

 private:
  nav::NavigationStack stack_;
  VoxelCloud cloud_;
};

}  // namespace slopenav::eval
