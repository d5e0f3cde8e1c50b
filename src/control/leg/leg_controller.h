// The leg controller: joint PD around targets plus feed-forward, and a Cartesian
// impedance at the foot, per leg (B is the body frame; p, v the foot relative to the body):
//   tau = J^T (f_ff + f_extra + Kp_c (p_des - p) + Kd_c (v_des - v))
//         + tau_ff + Kp_j (q_des - q) + Kd_j (qd_des - qd)
// with J = d p_BF / d q from the robot description's leg chain, and f_extra a
// compensator's force, applied on stance legs only. It runs every physics step; the
// plant's motor model then applies the torque limits.
#pragma once

#include <array>

#include "common/robot_state.h"
#include "model/robot_description.h"

namespace mmc::control {

struct LegCommand {
  Vec3 q_des = Vec3::Zero(), qd_des = Vec3::Zero(), tau_ff = Vec3::Zero();
  Vec3 kp_joint = Vec3::Zero(), kd_joint = Vec3::Zero();
  Vec3 p_des_B = Vec3::Zero(), v_des_B = Vec3::Zero(), f_ff_B = Vec3::Zero();
  Vec3 kp_cart = Vec3::Zero(), kd_cart = Vec3::Zero();  // diagonal gains, N/m and N s/m

  template <class A>
  void State(A& ar) {
    ar(q_des)(qd_des)(tau_ff)(kp_joint)(kd_joint)(p_des_B)(v_des_B)(f_ff_B)(kp_cart)(kd_cart);
  }
};

using LegCommands = std::array<LegCommand, kNumLegs>;

class LegController {
 public:
  // `robot` must outlive the controller.
  explicit LegController(const model::RobotDescription& robot) : robot_(&robot) {}

  // The joint torques, N m. f_extra_B: a force per leg in B (the force the foot
  // applies), added where `stance` is set.
  Vec12 Torques(const RobotState& s, const LegCommands& cmd, const LegVectors& f_extra_B,
                const std::array<bool, kNumLegs>& stance) const;

 private:
  const model::RobotDescription* robot_;
};

}  // namespace mmc::control
