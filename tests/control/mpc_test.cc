#include "control/mpc/convex_mpc.h"

#include <gtest/gtest.h>

#if MMC_WITH_ALGLIB
#include "qp/alglib_solver.h"
#endif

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
  ConvexMpc mpc(p, BodyModel{});
  const RobotState s = StandingState();
  mpc.Reset(s);
  MpcCommand cmd;
  cmd.ground_z_m = 0.0;
  ASSERT_TRUE(mpc.Update(s, Plan(true, true), cmd));
  Vec3 f = Vec3::Zero(), moment = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    f += mpc.forces()[leg];
    moment += (s.p_WF[leg] - s.p_WB).cross(mpc.forces()[leg]);
    EXPECT_NEAR(mpc.forces()[leg].z(), BodyModel{}.mass_kg * kGravity / 4, 0.5);
  }
  EXPECT_NEAR(f.z(), BodyModel{}.mass_kg * kGravity, 0.02 * BodyModel{}.mass_kg * kGravity);
  EXPECT_LT(f.head<2>().norm(), 0.5);
  EXPECT_LT(moment.norm(), 0.2);
}

TEST(MpcTest, SwingFeetGetNoForceAndStanceFeetStayInTheCone) {
  MpcParams p;
  ConvexMpc mpc(p, BodyModel{});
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
    EXPECT_LE(std::abs(f.x()), BodyModel{}.mu * f.z() + 1e-9);
    EXPECT_LE(std::abs(f.y()), BodyModel{}.mu * f.z() + 1e-9);
  }
  // the MPC decelerates the body: net horizontal force against the velocity
  EXPECT_LT((mpc.forces()[kFR] + mpc.forces()[kHL]).x(), 0.0);
#if MMC_WITH_ALGLIB
  // and its QP agrees with the reference solver
  qp::AlglibDenseIpmSolver ref;
  qp::QpResult r;
  ASSERT_EQ(ref.Solve(mpc.problem(), &r), qp::QpStatus::kOptimal);
  EXPECT_NEAR(r.objective, mpc.result().objective, 1e-6 * std::abs(r.objective));
#endif
}

TEST(MpcTest, AKnownDisturbanceInItsModelIsPlannedAgainst) {
  MpcParams p;
  const BodyModel body;
  ConvexMpc mpc(p, body);
  const RobotState s = StandingState();
  mpc.Reset(s);
  MpcCommand cmd;
  cmd.dw_dt_W = Vec3(0.0, 3.0, 0.0);   // something pitches the body nose-down
  cmd.dv_dt_W = Vec3(0.0, 0.0, -2.0);  // and pulls it down
  ASSERT_TRUE(mpc.Update(s, Plan(true, true), cmd));
  Vec3 f = Vec3::Zero(), moment = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    f += mpc.forces()[leg];
    moment += (s.p_WF[leg] - s.p_WB).cross(mpc.forces()[leg]);
  }
  // the weight plus m 2 m/s^2 (88.3 + 18 N), and about -I_yy 3 rad/s^2 = -0.78 N m of
  // pitch moment (the plan's first step also undoes what the disturbance will have done)
  EXPECT_NEAR(f.z(), body.mass_kg * (kGravity + 2.0), 4.0);
  EXPECT_LT(moment.y(), -0.6);
  EXPECT_GT(moment.y(), -1.6);
}

}  // namespace
}  // namespace mmc::control
