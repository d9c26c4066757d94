#pragma once
// Sampling of the MPC's N reference positions on the reference path P (the paper, Sec. Backend):
// the first is the point of P closest to the drone; the next ones follow along P at arc-length
// spacing v_r * dt; sampling stops at the end of P or where a sample leaves the corridor, and the
// remaining references repeat the last valid sample.
//
// "Leaves" is read literally: a sample outside the corridor ends the sampling only once an earlier
// sample was inside it. The start of P may lie outside the corridor (P_inf, the escape from an
// inflated cell, is not covered by the corridor, which is grown around P_no_inf); those samples are
// kept, so that the drone is drawn along the escape towards the corridor.

#include <vector>

#include "slopenav/common/types.hpp"
#include "slopenav/msgs/corridor.hpp"

namespace slopenav::control {

struct ReferenceSampling {
  enum class Stop {
    HorizonFilled,   ///< all N samples are on P
    PathEnd,         ///< the end of P was reached
    CorridorBorder,  ///< a sample left the corridor
  };
  Stop stop = Stop::HorizonFilled;
  int valid = 0;  ///< samples taken before the stop (the others repeat the last of them)
};

const char* toString(ReferenceSampling::Stop stop);

/// Fills `out` (its size is N) from the polyline `path`, which must have at least one vertex and
/// finite values; `spacing` >= 0 in metres. A point counts as inside the corridor when every face
/// holds to within `tolerance` metres.
ReferenceSampling sampleReferences(const std::vector<Vec3>& path, const msgs::Corridor& corridor,
                                   const Vec3& position, double spacing, std::vector<Vec3>& out,
                                   double tolerance = 1e-9);

}  // namespace slopenav::control
