#include "common/rotation.h"

#include <algorithm>
#include <cmath>

namespace mmc {

Vec3 RpyFromRotation(const Mat3& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  // With the nose straight up or down (cos(pitch) below 1e-8) R(2, 1) and R(2, 2) are
  // rounding: only roll - yaw (pitch pi/2) or roll + yaw (-pi/2) is defined, and it is
  // taken from rows 0 and 1, against the yaw found.
  if (std::hypot(R(2, 1), R(2, 2)) < 1e-8) {
    const double roll = R(2, 0) < 0 ? std::atan2(R(0, 1), R(1, 1)) + yaw : std::atan2(-R(0, 1), R(1, 1)) - yaw;
    return {std::remainder(roll, 2.0 * M_PI), pitch, yaw};
  }
  return {std::atan2(R(2, 1), R(2, 2)), pitch, yaw};
}

Mat3 RotationFromRpy(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

Mat3 RotationFromWxyz(const double* q) {
  return Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

Mat3 Skew(const Vec3& a) {
  Mat3 S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

}  // namespace mmc
