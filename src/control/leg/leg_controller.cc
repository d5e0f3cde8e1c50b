#include "control/leg/leg_controller.h"

#include "model/kinematics.h"

namespace mmc::control {

Vec12 LegTorques(const RobotState& s, const LegCommands& cmd) {
  Vec12 tau;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegCommand& c = cmd[leg];
    const Vec3 q = s.q.segment<3>(3 * leg), qd = s.qd.segment<3>(3 * leg);
    const Mat3 J = model::FootJacobianInBody(leg, q);
    const Vec3 p = model::FootPositionInBody(leg, q), v = J * qd;
    const Vec3 f = c.f_ff_B + c.kp_cart.cwiseProduct(c.p_des_B - p) + c.kd_cart.cwiseProduct(c.v_des_B - v);
    tau.segment<3>(3 * leg) = J.transpose() * f + c.tau_ff + c.kp_joint.cwiseProduct(c.q_des - q) +
                              c.kd_joint.cwiseProduct(c.qd_des - qd);
  }
  return tau;
}

}  // namespace mmc::control
