#pragma once
// Why the navigation stack's command is not plain tracking: a failure the stack detected in its
// inputs (joystick, map, localization), or one the controller found in its own inputs or QP.
// Every command carries one; the stack counts them (episodes and MPC ticks) and the flight
// summary reports them by name.

#include <cstddef>
#include <cstdint>

#include "slopenav/control/mpc_controller.hpp"

namespace slopenav::nav {

enum class FallbackCause : std::uint8_t {
  None,             ///< tracking
  CorridorFailure,  ///< no reference path or no corridor (the frontend says which stage failed)
  QpInfeasible,     ///< the MPC's QP is infeasible even with the recovery relaxation
  QpNotSolved,      ///< the solver stopped without a solution
  StaleOdometry,    ///< odometry older than the controller's timeout
  StaleMap,         ///< the map stopped updating (LiDAR dropout)
  StalePlan,        ///< reference path or corridor older than the controller's timeout
  InvalidJoystick,  ///< NaN or out-of-range sticks
  InvalidOdometry,  ///< non-finite odometry: no state to brake from
  InvalidPath,      ///< a reference path the controller cannot use
  StaleJoystick,    ///< no RC command for too long: the pilot's link is lost
  LioDegenerate,    ///< the LiDAR-inertial odometry reports a degenerate view
  LioNotReady,      ///< the odometry is still initialising
  TakeoffBlocked,   ///< the pilot asks for the take-off, but the map knows an obstacle above
  Count,            ///< not a cause: the number of causes above
};
inline constexpr std::size_t kFallbackCauseCount = static_cast<std::size_t>(FallbackCause::Count);

/// The cause's name in summaries and reports, e.g. "stale_map".
const char* toString(FallbackCause cause);
/// The cause of a controller's own fault (None stays None).
FallbackCause causeOf(control::ControlFault fault);

}  // namespace slopenav::nav
