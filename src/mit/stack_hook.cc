#include "mit/stack_hook.h"

#include <cmath>

#include "common/rotation.h"

namespace mmc::mit {

StackHook::StackHook(control::CompensatorStack* stack, const control::BodyModel* body,
                     const LegPermutation& mit_leg_to_ours)
    : stack_(stack), body_(body), leg_(mit_leg_to_ours) {
  context_.body = body_;
}

void SetBodyState(const Vec3& p_WB, const Vec3& v_WB, const Mat3& R_WB, const Vec3& w_B, RobotState* s) {
  s->p_WB = p_WB;
  s->v_WB = v_WB;
  s->R_WB = R_WB;
  s->w_B = w_B;
  s->q_WB = Quat(R_WB);
  s->rpy = RpyFromRotation(R_WB);
  s->v_B = R_WB.transpose() * v_WB;
  s->w_WB = R_WB * w_B;
}

void StackHook::Convert(const mmc_cs::HookInput& in) {
  RobotState& s = state_;
  s.time_s = in.time_s;
  SetBodyState(Eigen::Map<const Vec3>(in.p_W), Eigen::Map<const Vec3>(in.v_W),
               Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&in.R_WB[0][0]),
               Eigen::Map<const Vec3>(in.w_B), &s);
  for (int k = 0; k < kNumLegs; ++k) {
    const int leg = leg_[k];
    s.p_WF[leg] = s.p_WB + s.R_WB * Eigen::Map<const Vec3>(in.p_BF[k]);
    s.contact[leg] = in.stance[k];
    context_.stance[leg] = in.stance[k];
  }
  context_.cycle_phase = in.cycle_phase;
  context_.gait_period_s = in.gait_period_s;
  context_.v_cmd = Vec3(in.v_cmd[0], in.v_cmd[1], in.v_cmd[2]);
}

void StackHook::Reset(const mmc_cs::HookInput& in) {
  Convert(in);
  stack_->Reset(state_);
}

void StackHook::Compute(const mmc_cs::HookInput& in, double f_B[4][3]) {
  Convert(in);
  const std::int64_t index = std::llround(in.time_s / in.dt_s);
  const Tick tick{index, in.time_s};
  const control::CompensatorOutput& out = stack_->Update(tick, state_, context_);
  for (int k = 0; k < kNumLegs; ++k) {
    for (int i = 0; i < 3; ++i) f_B[k][i] = out.f_B[leg_[k]][i];
  }
}

}  // namespace mmc::mit
