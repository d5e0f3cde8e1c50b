// The state of the robot as the controller sees it (estimated or ground truth).
// Frames: W world (z up), B body (x forward, y left, z up), at the body origin,
// which is the torso's centre of mass.
#pragma once

#include <array>

#include "common/types.h"

namespace mmc {

struct RobotState {
  double time_s = 0.0;

  Vec3 p_WB = Vec3::Zero();          // body position in W, m
  Quat q_WB = Quat::Identity();      // body orientation
  Mat3 R_WB = Mat3::Identity();      // body-to-world rotation
  Vec3 rpy = Vec3::Zero();           // roll, pitch (+ nose-down), yaw, rad
  Vec3 v_WB = Vec3::Zero();          // body linear velocity in W, m/s
  Vec3 v_B = Vec3::Zero();           // the same, expressed in B
  Vec3 w_WB = Vec3::Zero();          // body angular velocity in W, rad/s
  Vec3 w_B = Vec3::Zero();           // the same, expressed in B

  Vec12 q = Vec12::Zero();           // joint positions (leg-major: abad, hip, knee), rad
  Vec12 qd = Vec12::Zero();          // joint velocities, rad/s
  Vec12 tau = Vec12::Zero();         // joint torques applied by the motors, N m

  LegVectors p_WF = ZeroLegVectors();  // foot positions in W, m
  std::array<bool, kNumLegs> contact{};  // foot touching the ground

  template <class A>
  void State(A& ar) {
    ar(time_s)(p_WB)(q_WB)(R_WB)(rpy)(v_WB)(v_B)(w_WB)(w_B)(q)(qd)(tau)(p_WF)(contact);
  }
};

}  // namespace mmc
