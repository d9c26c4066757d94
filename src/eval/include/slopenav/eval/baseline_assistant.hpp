#pragma once
// Baseline assistants that emulate the obstacle-avoidance modes of a camera-based commercial
// drone, as the paper describes the DJI Mavic 3's APAS (Sec. "Benchmark with DJI Mavic 3"):
//   Brake          stops when an obstacle is detected in the flight direction, within a large
//                  clearance of the body's path;
//   Normal Bypass  steers around obstacles keeping the same large clearance, hovers when none fits;
//   Nifty Bypass   the same with a small clearance: more passable, less safe.
// Their perception is camera-like: depth rays against the true scene with a limited range, and
// objects below the cameras' resolution are not seen — fine nets, and wires or branches thinner
// than one pixel's footprint at their distance (or than the stereo matcher's minimum width).
// Foliage, which a LiDAR beam may pass through, is a textured surface to a camera: seen, solid.
// They react only to what lies in the commanded direction: nothing makes them retreat from an
// obstacle that approaches a hovering drone (a walking person), as the paper observed.
// They fly with a good visual-inertial state estimate (the truth) and the vehicle's manual
// velocity controller; the sticks they pass on are the pilot's, redirected or zeroed.

#include <optional>
#include <string>

#include "slopenav/eval/assistant.hpp"
#include "slopenav/vehicle/manual_flight_controller.hpp"

namespace slopenav::eval {

enum class BaselineMode { Brake, NormalBypass, NiftyBypass };
const char* toString(BaselineMode mode);

struct DepthPerception {
  double range_m = 15.0;                      ///< depth beyond this is not measured
  double angular_resolution = degToRad(0.1);  ///< one pixel (about 4000 px over a 100 deg lens)
  double min_visible_thickness_m = 0.03;      ///< thinner structures never match in stereo
  bool sees_nets = false;                     ///< fine, texture-less nets are not seen

  /// Whether an object of this kind and thickness is seen at this distance.
  bool sees(world::ObjectKind kind, double thickness_m, double distance_m) const;
};

struct BaselineParams {
  BaselineMode mode = BaselineMode::Brake;
  DepthPerception perception;
  double rate_hz = 20.0;              ///< perception + decision rate
  double clearance_m = 1.0;           ///< kept around the body's path (mode dependent)
  double brake_margin_m = 1.5;        ///< stop this far from a detected obstacle (plus braking distance)
  double braking_deceleration = 3.0;  ///< m/s^2, for the braking distance
  double lookahead_s = 1.5;           ///< a bypass direction must be clear this far ahead (plus margin)
  /// The clearance is kept around the body's path: a tube of half-width body + clearance_m
  /// sideways and body + vertical_clearance_share * clearance_m above and below (the cameras
  /// that keep obstacle distance look ahead and sideways; the downward ones serve landing).
  double vertical_clearance_share = 0.5;
  /// The tube's cross-section is sampled by depth rays on rings this far apart (and at most
  /// this far apart along each ring): anything seen and wider than this inside it is found.
  double tube_sample_spacing_m = 0.15;

  /// The parameters of one mode (the paper's order of safety: Brake > Normal > Nifty).
  static BaselineParams forMode(BaselineMode mode);
};

class BaselineAssistant final : public Assistant {
 public:
  BaselineAssistant(const BaselineParams& params, const vehicle::ManualFlightParams& flight);
  std::string name() const override;
  void onOutputs(const sim::SensorOutputs& outputs, const sim::Simulator& sim) override;
  std::optional<nav::NavCommand> tick(TimeNs now) override;

 private:
  /// Free distance along a unit direction of the body's tube with its clearance: the shortest
  /// depth, over the rays that sample the tube's cross-section, to anything the cameras see.
  double freeDistance(const sim::Simulator& sim, const Vec3& direction) const;
  /// Depth along one ray to the first thing the cameras see (at most `limit`).
  double seenDepth(const sim::Simulator& sim, Vec3 origin, const Vec3& direction, double limit) const;
  void decide(const sim::Simulator& sim);

  BaselineParams params_;
  vehicle::ManualFlightParams flight_params_;
  vehicle::ManualFlightController controller_;
  msgs::JoystickCommand pilot_;
  msgs::JoystickCommand passed_on_;
  msgs::Odometry state_;
  bool has_state_ = false;
  TimeNs next_decision_ = 0;
  TimeNs next_control_ = 0;
};

}  // namespace slopenav::eval
