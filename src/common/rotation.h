// Orientation conventions: R_WB maps body to world, R_WB = Rz(yaw) Ry(pitch) Rx(roll).
// Pitch is a rotation about body +y (left), so a positive pitch is nose-down.
#pragma once

#include "common/types.h"

namespace mmc {

// (roll, pitch, yaw) in rad from R_WB: roll and yaw in [-pi, pi], pitch in [-pi/2, pi/2].
// At pitch +-pi/2 the yaw is R's heading as rounding leaves it, and the roll goes with it.
Vec3 RpyFromRotation(const Mat3& R_WB);

// R_WB from (roll, pitch, yaw) in rad.
Mat3 RotationFromRpy(const Vec3& rpy);

// Quaternion (w, x, y, z), MuJoCo order, to R_WB.
Mat3 RotationFromWxyz(const double* wxyz);

// Skew-symmetric matrix: Skew(a) b = a x b.
Mat3 Skew(const Vec3& a);

}  // namespace mmc
