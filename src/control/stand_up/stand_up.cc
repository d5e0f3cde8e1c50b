#include "control/stand_up/stand_up.h"

#include <algorithm>

namespace mmc::control {

StandUp::StandUp(const StandUpParams& params) : params_(params) {
  CheckParams(params_, "stand_up");
}

void StandUp::Reset(const RobotState& state) {
  q_start_ = state.q;
  t_start_s_ = state.time_s;
}

Vec12 StandUp::Update(const RobotState& state) {
  const double s = std::clamp((state.time_s - t_start_s_) / params_.rise_time_s, 0.0, 1.0);
  const double b = s * s * (3.0 - 2.0 * s);
  Vec12 tau;
  for (int k = 0; k < kNumJoints; ++k) {
    const double q_goal = params_.q_stand_rad[k % kJointsPerLeg];
    const double q_des = q_start_[k] + b * (q_goal - q_start_[k]);
    tau[k] = params_.kp * (q_des - state.q[k]) - params_.kd * state.qd[k];
  }
  return tau;
}

}  // namespace mmc::control
