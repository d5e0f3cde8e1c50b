#include "control/mpc/convex_mpc.h"

#include <gtest/gtest.h>

#include "qp/alglib_solver.h"

namespace mmc::control {
namespace {

RobotState StandingState() {
  RobotState s;
  s.p_WB = Vec3(0.0, 0.0, 0.29);
  const double x[4] = {0.19, 0.19, -0.19, -0.19}, y[4] = {-0.115, 0.115, -0.115, 0.115};
  for (int leg = 0; leg < kNumLegs; ++leg) s.p_WF[leg] = Vec3(x[leg], y[leg], 0.0);
  return s;
}

ContactPlan Plan(bool fr_hl, bool fl_hr) {
  ContactPlan plan{};
  for (auto& k : plan) k = {fr_hl, fl_hr, fl_hr, fr_hl};
  return plan;
}

TEST(MpcTest, HoldsTheBodyAgainstGravityOnFourFeet) {
  MpcParams p;
  ConvexMpc mpc(p, Vec3::Zero());
  const RobotState s = StandingState();
  mpc.Reset(s);
  MpcCommand cmd;
  cmd.ground_z_m = 0.0;
  ASSERT_TRUE(mpc.Update(s, Plan(true, true), cmd));
  Vec3 f = Vec3::Zero(), moment = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    f += mpc.forces()[leg];
    moment += (s.p_WF[leg] - s.p_WB).cross(mpc.forces()[leg]);
    EXPECT_NEAR(mpc.forces()[leg].z(), p.mass_kg * kGravity / 4, 0.5);
  }
  EXPECT_NEAR(f.z(), p.mass_kg * kGravity, 0.02 * p.mass_kg * kGravity);
  EXPECT_LT(f.head<2>().norm(), 0.5);
  EXPECT_LT(moment.norm(), 0.2);
}

TEST(MpcTest, SwingFeetGetNoForceAndStanceFeetStayInTheCone) {
  MpcParams p;
  ConvexMpc mpc(p, Vec3::Zero());
  RobotState s = StandingState();
  s.v_WB = Vec3(0.3, -0.1, 0.0);  // moving: the forces lean
  mpc.Reset(s);
  MpcCommand cmd;
  ASSERT_TRUE(mpc.Update(s, Plan(true, false), cmd));
  EXPECT_EQ(mpc.problem().num_vars(), 3 * 2 * p.horizon);  // swing feet eliminated
  EXPECT_EQ(mpc.forces()[kFL], Vec3::Zero());
  EXPECT_EQ(mpc.forces()[kHR], Vec3::Zero());
  for (int leg : {kFR, kHL}) {
    const Vec3& f = mpc.forces()[leg];
    EXPECT_GT(f.z(), 20.0);
    EXPECT_LE(std::abs(f.x()), p.mu * f.z() + 1e-9);
    EXPECT_LE(std::abs(f.y()), p.mu * f.z() + 1e-9);
  }
  // the MPC decelerates the body: net horizontal force against the velocity
  EXPECT_LT((mpc.forces()[kFR] + mpc.forces()[kHL]).x(), 0.0);
  // and its QP agrees with the reference solver
  qp::AlglibDenseIpmSolver ref;
  qp::QpResult r;
  ASSERT_EQ(ref.Solve(mpc.problem(), &r), qp::QpStatus::kOptimal);
  EXPECT_NEAR(r.objective, mpc.result().objective, 1e-6 * std::abs(r.objective));
}

TEST(MpcTest, AttitudeIntegralOnlyActsWhenMoving) {
  MpcParams p;
  p.attitude_integral = true;
  ConvexMpc mpc(p, Vec3::Zero());
  RobotState s = StandingState();
  s.rpy.y() = 0.05;  // nose-down
  s.R_WB = Eigen::AngleAxisd(0.05, Vec3::UnitY()).toRotationMatrix();
  mpc.Reset(s);
  MpcCommand cmd;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(mpc.Update(s, Plan(true, true), cmd));
  EXPECT_EQ(mpc.attitude_integral().y(), 0.0);  // in place: off
  s.v_WB.x() = 1.0;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(mpc.Update(s, Plan(true, true), cmd));
  EXPECT_NEAR(mpc.attitude_integral().y(), 5 * 0.026 * (0.0 - 0.05) / 1.0, 1e-12);
  EXPECT_NEAR(mpc.reference(0)[1], 1.0 * mpc.attitude_integral().y(), 1e-12);
}

}  // namespace
}  // namespace mmc::control
