#pragma once
// A sphere in some frame: the drone's body is approximated by a few of them for collision checks.

#include "slopenav/common/types.hpp"

namespace slopenav::vehicle {

struct Sphere {
  Vec3 center = Vec3::Zero();  ///< m
  double radius = 0.0;         ///< m
};

}  // namespace slopenav::vehicle
