// A compensator stack behind MMC_Controller's hook: the piece the robot's executable and
// the simulation's `mit` backend share.
//
// Each Compute, the hook's input becomes a RobotState (legs in our order, through
// `mit_leg_to_ours`): the body as SetBodyState makes it, and
//   p_WF,i = p_WB + R_WB p_BF,i;  contact_i = stance_i
// and a CompensatorContext (stance, the measured gait period and phase, the command, the
// nominal body model); the stack then runs at the controller's tick, index
// round(time_s / dt_s), so each compensator's period must be a whole number of ticks.
// The forces it returns (B, N, the foot on the ground) go back in Cheetah-Software's order.
#pragma once

#include <array>
#include <cstdint>

#include "common/robot_state.h"
#include "control/compensation/compensator_stack.h"
#include "leg_force_hook.h"

namespace mmc::mit {

// Cheetah-Software's leg k is our leg mit_leg_to_ours[k].
using LegPermutation = std::array<int, kNumLegs>;

// The body's part of *s from an estimate in W (p_WB m, v_WB m/s, R_WB) and w_B (rad/s):
// also q_WB, rpy, v_B = R_WB^T v_WB and w_WB = R_WB w_B. Joints and feet are left as they are.
void SetBodyState(const Vec3& p_WB, const Vec3& v_WB, const Mat3& R_WB, const Vec3& w_B, RobotState* s);

class StackHook final : public mmc_cs::LegForceHook {
 public:
  // Neither pointer is owned; `body` may be null.
  StackHook(control::CompensatorStack* stack, const control::BodyModel* body,
            const LegPermutation& mit_leg_to_ours);

  void Reset(const mmc_cs::HookInput& in) override;
  void Compute(const mmc_cs::HookInput& in, double f_B[4][3]) override;

  // The state the stack saw at the last call.
  const RobotState& state() const { return state_; }

 private:
  void Convert(const mmc_cs::HookInput& in);

  control::CompensatorStack* stack_;
  const control::BodyModel* body_;
  LegPermutation leg_;
  RobotState state_;
  control::CompensatorContext context_;
};

}  // namespace mmc::mit
