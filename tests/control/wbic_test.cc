// The WBIC's contract: the task hierarchy, the floating-base dynamics, the limits.
#include "control/wbc/wbic.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "model/mujoco_ptr.h"
#include "support/robot.h"

namespace mmc::control {
namespace {

using VecN = Wbic::VecN;
using MatN = Wbic::MatN;

// A trot's double support: FR and HL in stance, FL and HR swinging toward targets that
// lie 3 cm from where they are, the body 1 cm low and tilted 2 deg.
struct TrotFixture : ::testing::Test {
  const support::LoadedRobot& mc = support::MiniCheetah();
  Wbic wbic{mc.model.get(), mc.robot, WbicParams{}, 0.4};
  RobotState s = support::StateAt(mc.robot, Vec3(0.0, -0.8, 1.6), Vec3(0.0, 0.0, 0.28), Vec3(0.0, 0.035, 0.0));
  WbicCommand cmd;
  WbicOutput out;
  TrotFixture() {
    cmd.rpy_des.setZero();
    cmd.p_des_W = Vec3(0.0, 0.0, 0.29);
    cmd.stance = {true, false, false, true};
    for (int leg : {kFR, kHL}) cmd.f_mpc_W[leg] = Vec3(0.0, 0.0, 9.0 * 9.81 / 2);
    for (int leg : {kFL, kHR}) cmd.swing[leg].p = s.p_WF[leg] + Vec3(0.03, 0.0, 0.03);
    wbic.Update(s, cmd, &out);
  }
};

// MuJoCo's M, h and the stance-foot Jacobian at the state, computed here independently.
struct Dynamics {
  MatN M;
  VecN h;
  Eigen::Matrix<double, 3, Wbic::kNv> J[kNumLegs];
  Eigen::Matrix<double, 3, Wbic::kNv> J_ori;
};

Dynamics Evaluate(const support::LoadedRobot& mc, const RobotState& s) {
  const mjModel* m = mc.model.get();
  model::DataPtr d = model::MakeData(m);
  const auto& idx = mc.robot.index;
  for (int k = 0; k < 3; ++k) d->qpos[idx.root_qpos + k] = s.p_WB[k];
  d->qpos[idx.root_qpos + 3] = s.q_WB.w();
  d->qpos[idx.root_qpos + 4] = s.q_WB.x();
  d->qpos[idx.root_qpos + 5] = s.q_WB.y();
  d->qpos[idx.root_qpos + 6] = s.q_WB.z();
  for (int k = 0; k < kNumJoints; ++k) d->qpos[idx.qpos_adr[k]] = s.q[k];
  mj_forward(m, d.get());
  Dynamics dyn;
  mj_fullM(m, dyn.M.data(), d->qM);
  dyn.h = Eigen::Map<const VecN>(d->qfrc_bias);
  Eigen::Matrix<double, 3, Wbic::kNv, Eigen::RowMajor> jp, jr;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    mj_jacSite(m, d.get(), jp.data(), nullptr, idx.foot_site[leg]);
    dyn.J[leg] = jp;
  }
  mj_jacBody(m, d.get(), jp.data(), jr.data(), idx.body_id);
  dyn.J_ori = jr;
  return dyn;
}

using WbicTrotTest = TrotFixture;

TEST_F(WbicTrotTest, TheTreesMassMatrixInverseByBlocksIsTheDenseInverse) {
  // legs bent unevenly, so that no block is special
  RobotState bent = s;
  for (int k = 0; k < kNumJoints; ++k) bent.q[k] += 0.1 * (k % 5) - 0.2;
  const Dynamics dyn = Evaluate(mc, bent);
  std::array<int, kNumLegs> legs;
  for (int leg = 0; leg < kNumLegs; ++leg) legs[leg] = mc.robot.index.dof_adr[3 * leg];
  MatN inv;
  Wbic::InvertTreeMassMatrix(dyn.M, mc.robot.index.root_dof, legs, &inv);
  const MatN dense = dyn.M.llt().solve(MatN::Identity());
  EXPECT_LT((inv - dense).cwiseAbs().maxCoeff(), 1e-9 * dense.cwiseAbs().maxCoeff());
  EXPECT_LT((inv * dyn.M - MatN::Identity()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(WbicTrotTest, ContactIsTheFirstPriorityAndOrientationTheSecond) {
  TrotFixture& f = *this;
  ASSERT_TRUE(out.qp_ok);
  const Dynamics dyn = Evaluate(f.mc, f.s);
  // the stance feet do not move in any of the passes
  for (int leg : {kFR, kHL}) {
    EXPECT_LT((dyn.J[leg] * out.dq).norm(), 1e-9);
    EXPECT_LT((dyn.J[leg] * out.qd_cmd).norm(), 1e-9);
    EXPECT_LT((dyn.J[leg] * out.qdd_cmd).norm(), 1e-7);
  }
  // the orientation task is met exactly: Kp e + Kd (0 - w), with w = 0 here
  const Eigen::AngleAxisd err(f.s.R_WB.transpose());
  const Vec3 want = WbicParams{}.kp_ori * err.angle() * err.axis();
  EXPECT_LT((dyn.J_ori * out.qdd_cmd - want).norm(), 1e-6 * want.norm());
  // lower-priority tasks leave it unchanged: without swing targets it is the same
  WbicCommand no_swing = f.cmd;
  for (int leg : {kFL, kHR}) no_swing.swing[leg].p = f.s.p_WF[leg];
  WbicOutput out2;
  wbic.Update(f.s, no_swing, &out2);
  EXPECT_LT((dyn.J_ori * (out.qdd_cmd - out2.qdd_cmd)).norm(), 1e-6 * want.norm());
  // while the swing feet's accelerations do differ
  EXPECT_GT((dyn.J[kFL] * (out.qdd_cmd - out2.qdd_cmd)).norm(), 7.0);  // Kp 500 x 4.2 cm: 21 m/s^2
}

TEST_F(WbicTrotTest, TheTorquesSatisfyTheFloatingBaseDynamics) {
  TrotFixture& f = *this;
  ASSERT_TRUE(out.qp_ok);
  const Dynamics dyn = Evaluate(f.mc, f.s);
  VecN residual = dyn.M * out.qdd + dyn.h;
  for (int leg : {kFR, kHL}) residual -= dyn.J[leg].transpose() * out.f_W[leg];
  // M qdd + h - J_c^T f: zero on the unactuated base rows, the joint torques on the others
  EXPECT_LT(residual.head<6>().norm(), 1e-6);
  const auto& idx = f.mc.robot.index;
  for (int k = 0; k < kNumJoints; ++k) EXPECT_NEAR(residual[idx.dof_adr[k]], out.tau_ff[k], 1e-6);
}

TEST(WbicTest, StandingForcesAndTorquesStayWithinTheLimits) {
  const support::LoadedRobot& mc = support::MiniCheetah();
  const RobotState s = support::StateAt(mc.robot, mc.robot.StandPose().head<3>(), Vec3(0.0, 0.0, 0.29));
  WbicCommand cmd;
  cmd.p_des_W = s.p_WB;
  cmd.stance = {true, true, true, true};
  // an MPC that asks for too much sideways force: the QP brings it into the cone
  for (int leg = 0; leg < kNumLegs; ++leg) cmd.f_mpc_W[leg] = Vec3(0.0, 15.0, 9.0 * 9.81 / 4);
  Wbic wbic(mc.model.get(), mc.robot, WbicParams{}, 0.4);
  WbicOutput out;
  wbic.Update(s, cmd, &out);
  ASSERT_TRUE(out.qp_ok);
  double fz = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3& fl = out.f_W[leg];
    EXPECT_GE(fl.z(), 0.0);
    EXPECT_LE(std::abs(fl.x()), 0.4 * fl.z() + 1e-9);
    EXPECT_LE(std::abs(fl.y()), 0.4 * fl.z() + 1e-9);
    fz += fl.z();
  }
  // the robot's weight is carried (8.9 kg), and every joint is within its motor's cap
  EXPECT_NEAR(fz, 8.912 * 9.81, 1.5);  // measured 88.3 N
  const double cap[3] = {17.0, 17.0, 26.0};
  for (int k = 0; k < kNumJoints; ++k) EXPECT_LT(std::abs(out.tau_ff[k]), cap[k % 3]) << k;
  // standing still needs a few N m (measured 3.7 at most)
  EXPECT_LT(out.tau_ff.cwiseAbs().maxCoeff(), 8.0);
}

TEST_F(WbicTrotTest, ACopyIsAnIndependentController) {
  TrotFixture& f = *this;
  Wbic a(f.mc.model.get(), f.mc.robot, WbicParams{}, 0.4);
  WbicOutput out_a, out_b;
  a.Update(f.s, f.cmd, &out_a);
  Wbic b = a;
  RobotState other = f.s;
  other.p_WB.z() = 0.25;
  a.Update(other, f.cmd, &out_a);  // a's workspace now holds another state
  b.Update(f.s, f.cmd, &out_b);
  Wbic c(f.mc.model.get(), f.mc.robot, WbicParams{}, 0.4);
  WbicOutput out_c;
  c.Update(f.s, f.cmd, &out_c);
  EXPECT_EQ(out_b.tau_ff, out_c.tau_ff);
  EXPECT_NE(out_a.tau_ff, out_c.tau_ff);
}

}  // namespace
}  // namespace mmc::control
