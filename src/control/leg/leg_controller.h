// The leg controller: joint PD around targets plus feed-forward, and a Cartesian
// impedance at the foot, per leg (B is the body frame; p, v the foot relative to the body):
//   tau = J^T (f_ff + Kp_c (p_des - p) + Kd_c (v_des - v)) + tau_ff + Kp_j (q_des - q) + Kd_j (qd_des - qd)
// with J = d p_BF / d q the analytic leg Jacobian. It runs every physics step; the
// plant's motor model then applies the torque limits.
#pragma once

#include <array>

#include "common/robot_state.h"

namespace mmc::control {

struct LegCommand {
  Vec3 q_des = Vec3::Zero(), qd_des = Vec3::Zero(), tau_ff = Vec3::Zero();
  Vec3 kp_joint = Vec3::Zero(), kd_joint = Vec3::Zero();
  Vec3 p_des_B = Vec3::Zero(), v_des_B = Vec3::Zero(), f_ff_B = Vec3::Zero();
  Vec3 kp_cart = Vec3::Zero(), kd_cart = Vec3::Zero();  // diagonal gains, N/m and N s/m
};

using LegCommands = std::array<LegCommand, kNumLegs>;

// The joint torques for the commands, N m.
Vec12 LegTorques(const RobotState& s, const LegCommands& cmd);

}  // namespace mmc::control
