// What the robot's own sensors report (the estimator's input).
#pragma once

#include <array>

#include "common/types.h"

namespace mmc {

struct SensorData {
  double time_s = 0.0;
  Quat q_WB = Quat::Identity();  // IMU orientation
  Vec3 gyro_B = Vec3::Zero();    // IMU angular velocity, rad/s, in B
  Vec3 accel_B = Vec3::Zero();   // IMU specific force, m/s^2, in B (reads +g at rest)
  Vec12 q = Vec12::Zero();       // joint encoders, rad
  Vec12 qd = Vec12::Zero();      // joint rates, rad/s
  Vec12 tau = Vec12::Zero();     // joint torques applied, N m
  std::array<bool, kNumLegs> contact{};  // foot touch sensors

  template <class A>
  void State(A& ar) {
    ar(time_s)(q_WB)(gyro_B)(accel_B)(q)(qd)(tau)(contact);
  }
};

}  // namespace mmc
