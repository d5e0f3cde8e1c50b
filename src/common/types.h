// Small fixed-size types shared by every layer.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace mmc {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

inline constexpr int kNumLegs = 4;
inline constexpr int kJointsPerLeg = 3;
inline constexpr int kNumJoints = kNumLegs * kJointsPerLeg;

// One 3-vector per leg. Eigen leaves a default-constructed vector uninitialised, so
// std::array<Vec3, 4>{} is NOT zero: start from ZeroLegVectors().
using LegVectors = std::array<Eigen::Vector3d, 4>;  // indexed by Leg
inline LegVectors ZeroLegVectors() {
  LegVectors v;
  for (auto& x : v) x.setZero();
  return v;
}

// The controller's leg order, as in the MIT controller: right front, left front, right
// hind, left hind. A robot's description lists its legs in this order.
enum Leg : int { kFR = 0, kFL = 1, kHR = 2, kHL = 3 };

inline constexpr double kDegPerRad = 57.29577951308232;
inline constexpr double kGravity = 9.81;  // m/s^2, the controller's belief

}  // namespace mmc
