#include "control/leg/leg_controller.h"

namespace mmc::control {

Vec12 LegController::Torques(const RobotState& s, const LegCommands& cmd,
                             const LegVectors& f_extra_B,
                             const std::array<bool, kNumLegs>& stance) const {
  Vec12 tau;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegCommand& c = cmd[leg];
    const Vec3 q = s.q.segment<3>(3 * leg), qd = s.qd.segment<3>(3 * leg);
    Vec3 p;
    Mat3 J;
    robot_->legs[leg].FootPositionAndJacobian(q, &p, &J);
    const Vec3 v = J * qd;
    const Vec3 f_ff = stance[leg] ? Vec3(c.f_ff_B + f_extra_B[leg]) : c.f_ff_B;
    const Vec3 f = f_ff + c.kp_cart.cwiseProduct(c.p_des_B - p) + c.kd_cart.cwiseProduct(c.v_des_B - v);
    tau.segment<3>(3 * leg) = J.transpose() * f + c.tau_ff + c.kp_joint.cwiseProduct(c.q_des - q) +
                              c.kd_joint.cwiseProduct(c.qd_des - qd);
  }
  return tau;
}

}  // namespace mmc::control
