#include "control/mpc/convex_mpc.h"

#include <gtest/gtest.h>

#include <random>
#include <unsupported/Eigen/MatrixFunctions>

#include "common/rotation.h"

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

// The continuous model of the header, written out: x' = A x + B(r) u, with the lever arms
// r_i held over the step.
struct Continuous {
  Eigen::Matrix<double, 13, 13> A = Eigen::Matrix<double, 13, 13>::Zero();
  Eigen::Matrix<double, 13, 12> B = Eigen::Matrix<double, 13, 12>::Zero();
};

Continuous ContinuousModel(const BodyModel& body, double yaw, const LegVectors& r, const Vec3& dw_dt_W,
                           const Vec3& dv_dt_W) {
  const Mat3 Rz = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  const Mat3 I_W = Rz * body.inertia_B.asDiagonal() * Rz.transpose();
  Continuous c;
  c.A.block<3, 3>(0, 6) = Rz.transpose();   // d(rpy)/dt = Rz^T w
  c.A.block<3, 3>(3, 9) = Mat3::Identity();  // dp/dt = v
  // the last state is the constant -g: the disturbances and gravity enter through it
  c.A.block<3, 1>(6, 12) = dw_dt_W / -kGravity;
  c.A.block<3, 1>(9, 12) = (dv_dt_W + Vec3(0, 0, -kGravity)) / -kGravity;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    c.B.block<3, 3>(6, 3 * leg) = I_W.inverse() * Skew(r[leg]);
    c.B.block<3, 3>(9, 3 * leg) = Mat3::Identity() / body.mass_kg;
  }
  return c;
}

// The zero-order hold against the matrix exponential of [[A, B], [0, 0]] dt: exact, with
// the disturbance and a turned body.
TEST(MpcDiscretisationTest, IsTheMatrixExponentialOfTheContinuousModel) {
  MpcParams p;
  p.horizon = 3;
  p.lever_arms = LeverArms::kHeld;
  BodyModel body;
  body.com_B = Vec3(0.01, -0.005, -0.02);
  ConvexMpc mpc(p, body);
  RobotState s = StandingState();
  s.rpy = Vec3(0.05, -0.1, 0.7);
  s.R_WB = RotationFromRpy(s.rpy);
  mpc.Reset(s);
  MpcCommand cmd;
  cmd.dw_dt_W = Vec3(0.5, -2.0, 0.3);
  cmd.dv_dt_W = Vec3(0.2, 0.1, -1.5);
  ASSERT_TRUE(mpc.Update(s, Plan(true, true), cmd));
  const Vec3 p_com = s.p_WB + s.R_WB * body.com_B;
  LegVectors r;
  for (int leg = 0; leg < kNumLegs; ++leg) r[leg] = s.p_WF[leg] - p_com;
  const Continuous c = ContinuousModel(body, s.rpy.z(), r, cmd.dw_dt_W, cmd.dv_dt_W);
  Eigen::Matrix<double, 25, 25> M = Eigen::Matrix<double, 25, 25>::Zero();
  M.topLeftCorner<13, 13>() = c.A * p.period_s;
  M.topRightCorner<13, 12>() = c.B * p.period_s;
  const Eigen::Matrix<double, 25, 25> E = M.exp();
  const Eigen::Matrix<double, 13, 12> B_d = E.topRightCorner(13, 12);
  EXPECT_LT((mpc.a_d() - E.topLeftCorner(13, 13)).norm(), 1e-12);
  for (int k = 0; k < p.horizon; ++k) EXPECT_LT((mpc.b_d(k) - B_d).norm(), 1e-12 * B_d.norm()) << k;
  // A^3 = 0: A_d - I = A dt + A^2 dt^2 / 2 is nilpotent of order 3
  const Eigen::Matrix<double, 13, 13> N = mpc.a_d() - Eigen::Matrix<double, 13, 13>::Identity();
  EXPECT_GT((N * N).norm(), 1e-6);
  EXPECT_LT((N * N * N).norm(), 1e-15);
}

// The lever arm r of foot i at step k, read back from B_d(k): rows 6-8 are I_W^-1 [r]x dt.
Vec3 LeverArm(const ConvexMpc& mpc, int k, int leg, double yaw) {
  const Mat3 Rz = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  const Mat3 I_W = Rz * mpc.body().inertia_B.asDiagonal() * Rz.transpose();
  const Mat3 S = I_W * mpc.b_d(k).block<3, 3>(6, 3 * leg) / mpc.period_s();
  return Vec3(S(2, 1), S(0, 2), S(1, 0));
}

// Predicted lever arms: from the COM moving with the command (mid-step), to where each
// foot pushes: its stance position, its footstep once it lands, and one stride beyond its
// last foothold at each later touchdown.
TEST(MpcDiscretisationTest, PredictedLeverArmsFollowTheCommandAndTheFootholds) {
  MpcParams p;  // predicted, 10 steps of 26 ms
  BodyModel body;
  body.com_B = Vec3(0.01, 0.0, -0.01);
  ConvexMpc mpc(p, body);
  RobotState s = StandingState();
  s.rpy = Vec3(0.0, 0.0, 0.4);
  s.R_WB = RotationFromRpy(s.rpy);
  mpc.Reset(s);
  // FR: stance, swing from step 3, down again at 6; FL: swing, down at 4; HR: stance;
  // HL: swing, down at 2, swing at 5, down again at 7
  ContactPlan plan{};
  for (int k = 0; k < p.horizon; ++k) plan[k] = {k < 3 || k >= 6, k >= 4, true, (k >= 2 && k < 5) || k >= 7};
  MpcCommand cmd;
  cmd.v_des = Vec3(0.8, 0.1, 0.0);
  cmd.gait_period_s = 0.4;
  cmd.foothold_W = {Vec3(0.2, -0.1, 0.0), Vec3(0.25, 0.12, 0.01), Vec3(-0.18, -0.11, 0.0), Vec3(-0.15, 0.1, -0.01)};
  ASSERT_TRUE(mpc.Update(s, plan, cmd));
  const Vec3 v_W = Eigen::AngleAxisd(0.4, Vec3::UnitZ()) * cmd.v_des;
  const Vec3 stride = v_W * cmd.gait_period_s, p_com = s.p_WB + s.R_WB * body.com_B;
  for (int k = 0; k < p.horizon; ++k) {
    const Vec3 p_k = p_com + v_W * ((k + 0.5) * p.period_s);
    const LegVectors foothold = {cmd.foothold_W[kFR] + (k >= 6 ? stride : Vec3::Zero()), cmd.foothold_W[kFL],
                                 cmd.foothold_W[kHR], cmd.foothold_W[kHL] + (k >= 7 ? stride : Vec3::Zero())};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!plan[k][leg]) continue;
      EXPECT_LT((LeverArm(mpc, k, leg, 0.4) - (foothold[leg] - p_k)).norm(), 1e-12) << "step " << k << " leg " << leg;
    }
  }
  // held: the feet where they stand, from the COM now, at every step
  p.lever_arms = LeverArms::kHeld;
  ConvexMpc held(p, body);
  held.Reset(s);
  ASSERT_TRUE(held.Update(s, plan, cmd));
  for (int k = 0; k < p.horizon; ++k) {
    EXPECT_LT((LeverArm(held, k, kHR, 0.4) - (s.p_WF[kHR] - p_com)).norm(), 1e-12) << k;
  }
}

// The condensed QP against a rollout of the discrete model: B_qp U is what U does to the
// predicted states, and 1/2 U^T H U + g^T U is the cost sum_k |x_k - x_ref,k|^2_Q +
// alpha |U|^2 less its value at U = 0.
TEST(MpcCondensedQpTest, MatchesARolloutOfTheDiscreteModel) {
  MpcParams p;
  ConvexMpc mpc(p, BodyModel{});
  RobotState s = StandingState();
  s.v_WB = Vec3(0.3, -0.1, 0.05);
  s.w_WB = Vec3(0.1, 0.2, -0.1);
  s.rpy = Vec3(0.02, 0.03, 0.1);
  s.R_WB = RotationFromRpy(s.rpy);
  mpc.Reset(s);
  ContactPlan plan = Plan(true, false);
  for (int k = 5; k < p.horizon; ++k) plan[k] = {false, true, true, false};
  MpcCommand cmd;
  cmd.v_des = Vec3(0.5, 0.0, 0.0);
  ASSERT_TRUE(mpc.Update(s, plan, cmd));
  const int n = p.horizon, nvar = mpc.problem().num_vars();
  ASSERT_EQ(nvar, 3 * 2 * n);
  Eigen::Matrix<double, 13, 1> x0;
  x0 << s.rpy, s.p_WB + s.R_WB * mpc.com_offset_B(), s.w_WB, s.v_WB, -kGravity;
  // the predicted states x_1..x_N for forces U
  auto rollout = [&](const Eigen::VectorXd& U) {
    Eigen::VectorXd X(13 * n);
    Eigen::Matrix<double, 13, 1> x = x0;
    for (int k = 0; k < n; ++k) {
      Eigen::Matrix<double, 12, 1> u = Eigen::Matrix<double, 12, 1>::Zero();
      for (int leg = 0; leg < kNumLegs; ++leg) {
        if (mpc.variable(k, leg) >= 0) u.segment<3>(3 * leg) = U.segment<3>(mpc.variable(k, leg));
      }
      x = mpc.a_d() * x + mpc.b_d(k) * u;
      X.segment<13>(13 * k) = x;
    }
    return X;
  };
  auto cost = [&](const Eigen::VectorXd& U) {
    const Eigen::VectorXd X = rollout(U);
    double J = p.alpha * U.squaredNorm();
    for (int k = 0; k < n; ++k) {
      for (int i = 0; i < 12; ++i) J += p.weights[i] * std::pow(X[13 * k + i] - mpc.reference(k)[i], 2);
    }
    return J;
  };
  std::mt19937 rng(11);
  std::normal_distribution<double> force(0.0, 30.0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nvar);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd U(nvar);
    for (int i = 0; i < nvar; ++i) U[i] = force(rng);
    const Eigen::VectorXd dX = rollout(U) - rollout(zero);
    EXPECT_LT((mpc.b_qp() * U - dX).norm(), 1e-9 * dX.norm());
    const double qp_cost = 0.5 * U.dot(mpc.problem().H * U) + mpc.problem().g.dot(U);
    const double dJ = cost(U) - cost(zero);
    EXPECT_NEAR(qp_cost, dJ, 1e-9 * std::abs(dJ));
  }
}

// The reference starts at most max_lead_m ahead of (or behind) the COM, however long the
// command has run against a body that does not move.
TEST(MpcTest, TheReferenceStaysWithinItsLeadOfTheBody) {
  MpcParams p;
  ConvexMpc mpc(p, BodyModel{});
  const RobotState s = StandingState();
  mpc.Reset(s);
  MpcCommand cmd;
  cmd.v_des = Vec3(2.0, -1.0, 0.0);
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(mpc.Update(s, Plan(true, true), cmd));
  const double dt = p.period_s;
  // step 1 of the plan: the clamped start, plus one step of the command
  EXPECT_NEAR(mpc.reference(0)[3], s.p_WB.x() + p.max_lead_m + 2.0 * dt, 1e-12);
  EXPECT_NEAR(mpc.reference(0)[4], s.p_WB.y() - p.max_lead_m - 1.0 * dt, 1e-12);
  EXPECT_NEAR(mpc.reference(p.horizon - 1)[3], s.p_WB.x() + p.max_lead_m + 2.0 * p.horizon * dt, 1e-12);
  // the height is the body's reference above the ground, whatever the command
  EXPECT_NEAR(mpc.reference(0)[5], BodyModel{}.height_m, 1e-12);
  // and the start comes back with the command reversed
  cmd.v_des = Vec3(-2.0, 0.0, 0.0);
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(mpc.Update(s, Plan(true, true), cmd));
  EXPECT_NEAR(mpc.reference(0)[3], s.p_WB.x() - p.max_lead_m - 2.0 * dt, 1e-12);
}

}  // namespace
}  // namespace mmc::control
