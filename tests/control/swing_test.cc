#include "control/swing/swing.h"

#include <gtest/gtest.h>

#include "support/robot.h"

namespace mmc::control {
namespace {

TEST(SwingTest, BezierEndpointsApexAndDerivatives) {
  const Vec3 p0(0.1, -0.1, 0.015), pf(0.25, -0.05, 0.04);
  const double h = 0.06, T = 0.13;
  EXPECT_LT((BezierSwing(p0, pf, h, 0.0, T).p - p0).norm(), 1e-15);
  EXPECT_LT((BezierSwing(p0, pf, h, 1.0, T).p - pf).norm(), 1e-15);
  EXPECT_NEAR(BezierSwing(p0, pf, h, 0.5, T).p.z(), p0.z() + h, 1e-15);
  EXPECT_LT(BezierSwing(p0, pf, h, 0.0, T).v.norm(), 1e-15);  // lifts off and lands at rest
  EXPECT_LT(BezierSwing(p0, pf, h, 1.0, T).v.norm(), 1e-15);
  // v and a are the time derivatives (phase advances at 1 / T)
  const double ds = 1e-6;
  for (double s = 0.05; s < 1.0; s += 0.1) {
    if (std::abs(s - 0.5) < 0.01) continue;
    const FootTarget a = BezierSwing(p0, pf, h, s - ds, T), b = BezierSwing(p0, pf, h, s + ds, T);
    const FootTarget m = BezierSwing(p0, pf, h, s, T);
    EXPECT_LT(((b.p - a.p) / (2 * ds / (1 / T)) - m.v).norm(), 1e-6) << s;
    EXPECT_LT(((b.v - a.v) / (2 * ds / (1 / T)) - m.a).norm(), 1e-4) << s;
  }
}

TEST(SwingTest, FootstepFollowsTheRaibertRuleAndClamps) {
  SwingPlanner planner{SwingParams{}, support::MiniCheetah().robot};
  RobotState s;
  s.p_WB = Vec3(1.0, 2.0, 0.3);
  s.v_WB = Vec3(1.0, 0.0, 0.0);
  for (int leg = 0; leg < kNumLegs; ++leg) s.p_WF[leg] = Vec3(1.0, 2.0, 0.015);
  planner.Reset(s);
  GaitPhase phase;
  for (auto& p : phase.legs) p = LegPhase{false, 0.2, 0.13, 0.13, 0.1};
  GroundPlane ground;
  ground.set_foot_radius(0.015);
  ground.Reset(RobotState{});  // feet at the origin: flat ground at z = -0.015
  const Vec3 v_des(1.0, 0.0, 0.0);
  planner.Update(s, phase, v_des, 0.0, ground);
  // FR: hip (0.19, -0.049 - 0.065) + v_des * 0.1 + 0.5 * v * 0.13, no velocity error
  const Vec3 f = planner.footstep(kFR);
  EXPECT_NEAR(f.x(), 1.0 + 0.19 + 0.1 + 0.065, 1e-12);
  EXPECT_NEAR(f.y(), 2.0 - 0.114, 1e-12);
  // a fast body hits the +-0.3 m clamp
  s.v_WB = Vec3(6.0, 0.0, 0.0);
  planner.Update(s, phase, Vec3(6.0, 0, 0), 0.0, ground);
  EXPECT_NEAR(planner.footstep(kFR).x(), 1.0 + 0.19 + 0.3, 1e-12);
}

}  // namespace
}  // namespace mmc::control
