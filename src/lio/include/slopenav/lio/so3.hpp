#pragma once
// The rotation group SO(3): exponential and logarithm maps and the right Jacobian, the tools of
// the error-state filter. Rotation vectors are axis * angle in radians; perturbations are applied
// on the right (R * Exp(dtheta)), as in the filter's error state.

#include "slopenav/common/types.hpp"

namespace slopenav::lio {

/// Exp: rotation vector to rotation (Rodrigues); exact down to zero angle.
Quat expSO3(const Vec3& rotation_vector);
/// Log: rotation to rotation vector with angle in [0, pi].
Vec3 logSO3(const Quat& rotation);
/// Right Jacobian Jr(phi): Exp(phi + d) ~= Exp(phi) * Exp(Jr(phi) * d) for small d.
Mat3 rightJacobianSO3(const Vec3& phi);
/// Inverse of the right Jacobian: Log(Exp(phi) * Exp(d)) ~= phi + JrInv(phi) * d.
Mat3 rightJacobianInverseSO3(const Vec3& phi);

}  // namespace slopenav::lio
