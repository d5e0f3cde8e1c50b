#include "control/leg/leg_controller.h"

#include <gtest/gtest.h>

#include "support/mini_cheetah_fk.h"
#include "support/robot.h"

namespace mmc::control {
namespace {

RobotState Posed() {
  RobotState s;
  const Vec3 q[4] = {{0.1, -0.7, 1.5}, {-0.05, -0.9, 1.7}, {0.0, -0.8, 1.4}, {0.2, -0.6, 1.9}};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    s.q.segment<3>(3 * leg) = q[leg];
    s.qd.segment<3>(3 * leg) = Vec3(0.3, -1.0, 2.0) * (leg + 1);
  }
  return s;
}

TEST(LegControllerTest, AFootForceMapsThroughTheLegJacobianTranspose) {
  const LegController legs(support::MiniCheetah().robot);
  const RobotState s = Posed();
  LegCommands cmd{};
  const Vec3 f(5.0, -3.0, -40.0);
  for (auto& c : cmd) c.f_ff_B = f;
  const Vec12 tau = legs.Torques(s, cmd, ZeroLegVectors(), {true, true, true, true});
  // against the Mini Cheetah's closed-form Jacobian
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 expected = support::FootJacobianInBody(leg, s.q.segment<3>(3 * leg)).transpose() * f;
    EXPECT_LT((tau.segment<3>(3 * leg) - expected).norm(), 1e-12) << leg;
    EXPECT_GT(expected.norm(), 1.0);
  }
}

TEST(LegControllerTest, ExtraForcesActOnStanceLegsOnly) {
  const LegController legs(support::MiniCheetah().robot);
  const RobotState s = Posed();
  LegCommands cmd{};
  LegVectors extra = ZeroLegVectors();
  for (auto& e : extra) e = Vec3(0.0, 0.0, -20.0);
  const Vec12 none = legs.Torques(s, cmd, ZeroLegVectors(), {true, false, false, true});
  const Vec12 with = legs.Torques(s, cmd, extra, {true, false, false, true});
  for (int leg : {kFL, kHR}) EXPECT_EQ(with.segment<3>(3 * leg), none.segment<3>(3 * leg));
  for (int leg : {kFR, kHL}) EXPECT_GT((with - none).segment<3>(3 * leg).norm(), 1.0);
}

TEST(LegControllerTest, JointAndCartesianGainsPullTowardsTheTargets) {
  const LegController legs(support::MiniCheetah().robot);
  RobotState s = Posed();
  s.qd.setZero();
  LegCommands cmd{};
  // joint PD alone: 3 N m/rad towards a target 0.1 rad away on every joint
  for (auto& c : cmd) {
    c.kp_joint.setConstant(3.0);
    c.q_des = Vec3::Zero();
  }
  for (int leg = 0; leg < kNumLegs; ++leg) cmd[leg].q_des = s.q.segment<3>(3 * leg) + Vec3::Constant(0.1);
  Vec12 tau = legs.Torques(s, cmd, ZeroLegVectors(), {});
  EXPECT_LT((tau - Vec12::Constant(0.3)).norm(), 1e-12);
  // a Cartesian spring: the foot is pushed towards p_des (the work J^T f . dq > 0)
  LegCommands cart{};
  const Vec3 p = support::MiniCheetah().robot.legs[kFR].FootPosition(s.q.segment<3>(0));
  cart[kFR].kp_cart.setConstant(500.0);
  cart[kFR].p_des_B = p + Vec3(0.0, 0.0, -0.02);
  tau = legs.Torques(s, cart, ZeroLegVectors(), {});
  const Mat3 J = support::FootJacobianInBody(kFR, s.q.segment<3>(0));
  EXPECT_LT((tau.segment<3>(0) - J.transpose() * Vec3(0.0, 0.0, -10.0)).norm(), 1e-9);
  EXPECT_EQ(tau.tail(9).norm(), 0.0);
}

}  // namespace
}  // namespace mmc::control
