#include "slopenav/nav/fallback_cause.hpp"

namespace slopenav::nav {

const char* toString(FallbackCause cause) {
  switch (cause) {
    case FallbackCause::None:
      return "none";
    case FallbackCause::CorridorFailure:
      return "corridor_failure";
    case FallbackCause::QpInfeasible:
      return "qp_infeasible";
    case FallbackCause::QpNotSolved:
      return "qp_not_solved";
    case FallbackCause::StaleOdometry:
      return "stale_odometry";
    case FallbackCause::StaleMap:
      return "stale_map";
    case FallbackCause::StalePlan:
      return "stale_plan";
    case FallbackCause::InvalidJoystick:
      return "invalid_joystick";
    case FallbackCause::InvalidOdometry:
      return "invalid_odometry";
    case FallbackCause::InvalidPath:
      return "invalid_path";
    case FallbackCause::StaleJoystick:
      return "stale_joystick";
    case FallbackCause::LioDegenerate:
      return "lio_degenerate";
    case FallbackCause::LioNotReady:
      return "lio_not_ready";
    case FallbackCause::TakeoffBlocked:
      return "takeoff_blocked";
    case FallbackCause::Count:
      break;
  }
  return "unknown";
}

FallbackCause causeOf(control::ControlFault fault) {
  using control::ControlFault;
  switch (fault) {
    case ControlFault::None:
      return FallbackCause::None;
    case ControlFault::CorridorFailure:
      return FallbackCause::CorridorFailure;
    case ControlFault::QpInfeasible:
      return FallbackCause::QpInfeasible;
    case ControlFault::QpNotSolved:
      return FallbackCause::QpNotSolved;
    case ControlFault::StaleOdometry:
      return FallbackCause::StaleOdometry;
    case ControlFault::StalePlan:
      return FallbackCause::StalePlan;
    case ControlFault::InvalidOdometry:
      return FallbackCause::InvalidOdometry;
    case ControlFault::InvalidPath:
      return FallbackCause::InvalidPath;
  }
  return FallbackCause::None;
}

}  // namespace slopenav::nav
