#pragma once
// What a consumer of LiDAR frames needs of a sensor's scan pattern: the direction of the beam of
// a line fired at a time. The mapping module recovers from it the beams of returns that came back
// as points at the sensor origin (no return, or near-range blindness), which carry only their
// firing time and line.
//
// The simulated Livox Mid-360 (`Mid360Pattern`) is one; a real unit is another, built from the
// pattern its maker publishes (or one recorded from the unit itself in a closed room, where every
// beam returns).

#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::msgs {

class BeamPattern {
 public:
  virtual ~BeamPattern() = default;

  /// Number of laser lines; a return's line is in [0, lines()).
  virtual int lines() const = 0;
  /// Unit direction, sensor frame, of the beam of `line` fired at time t (the shared clock).
  /// Called from several threads at once (the map's team), so it must not change any state.
  virtual Vec3 direction(TimeNs t, int line) const = 0;
};

}  // namespace slopenav::msgs
