// The hook between MMC_Controller and a compensator stack: legs permuted both ways, the
// state rebuilt from the hook's input, the stack's safety stage and its rates kept.
#include "mit/stack_hook.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/rotation.h"
#include "compensators/constant_force/constant_force.h"

namespace mmc::mit {
namespace {

mmc_cs::HookInput Input(double t_s) {
  mmc_cs::HookInput in;
  in.time_s = t_s;
  in.dt_s = 0.002;
  const Mat3 R = RotationFromRpy(Vec3(0.1, -0.2, 0.3));
  for (int i = 0; i < 3; ++i) {
    in.p_W[i] = 0.1 * (i + 1);
    in.v_W[i] = 0.5 - 0.2 * i;
    in.w_B[i] = 0.05 * i;
    for (int j = 0; j < 3; ++j) in.R_WB[i][j] = R(i, j);
  }
  for (int k = 0; k < 4; ++k) {
    in.p_BF[k][0] = k < 2 ? 0.19 : -0.19;
    in.p_BF[k][1] = k % 2 ? 0.1 : -0.1;
    in.p_BF[k][2] = -0.29;
    in.stance[k] = k == 0 || k == 3;
  }
  in.gait_period_s = 0.26;
  return in;
}

control::CompensatorStack Stack(double period_s, double max_force_n) {
  compensators::ConstantForceParams p;
  p.enabled = true;
  p.period_s = period_s;
  for (int i = 0; i < 12; ++i) p.f_B_n[i] = 1.0 + i;  // leg l, axis a: 1 + 3 l + a
  std::vector<std::unique_ptr<control::Compensator>> c;
  c.push_back(std::make_unique<compensators::ConstantForce>(p));
  return control::CompensatorStack(std::move(c), {max_force_n, 1e12}, 0.002);
}

TEST(StackHookTest, ForcesGoBackToTheLegsTheyWereComputedFor) {
  control::CompensatorStack stack = Stack(0.002, 1e9);
  // MIT's leg k is our leg perm[k]
  const LegPermutation perm = {1, 0, 3, 2};
  StackHook hook(&stack, nullptr, perm);
  const mmc_cs::HookInput in = Input(0.0);
  hook.Reset(in);
  double f[4][3];
  hook.Compute(in, f);
  for (int k = 0; k < 4; ++k) {
    for (int a = 0; a < 3; ++a) EXPECT_EQ(f[k][a], 1.0 + 3 * perm[k] + a) << "MIT leg " << k;
  }
  // the state is in our order: MIT's stance legs 0 and 3 are our 1 and 2
  const RobotState& s = hook.state();
  EXPECT_TRUE(s.contact[1] && s.contact[2] && !s.contact[0] && !s.contact[3]);
  const Vec3 p_BF_mit0(in.p_BF[0][0], in.p_BF[0][1], in.p_BF[0][2]);
  EXPECT_LT((s.p_WF[1] - (s.p_WB + s.R_WB * p_BF_mit0)).norm(), 1e-12);
  EXPECT_NEAR(s.rpy.x(), 0.1, 1e-12);
  EXPECT_NEAR(s.rpy.y(), -0.2, 1e-12);
  EXPECT_LT((s.R_WB * s.v_B - s.v_WB).norm(), 1e-12);
}

TEST(StackHookTest, TheStacksSafetyStageAndRatesHold) {
  // a 10 N cap on each leg's norm, and an update every 5 ticks
  control::CompensatorStack stack = Stack(0.01, 10.0);
  StackHook hook(&stack, nullptr, {0, 1, 2, 3});
  hook.Reset(Input(0.0));
  double f[4][3];
  hook.Compute(Input(0.004), f);  // tick 2: not due, nothing yet
  EXPECT_EQ(f[3][2], 0.0);
  hook.Compute(Input(0.010), f);  // tick 5: due
  const double norm = std::sqrt(f[3][0] * f[3][0] + f[3][1] * f[3][1] + f[3][2] * f[3][2]);
  EXPECT_NEAR(norm, 10.0, 1e-9);
  EXPECT_NEAR(f[3][2] / f[3][0], 12.0 / 10.0, 1e-9);  // scaled, not reshaped
  EXPECT_EQ(stack.counts().norm_clamped, 1);
}

}  // namespace
}  // namespace mmc::mit
