#include "control/stand_up/stand_up.h"

#include <algorithm>

namespace mmc::control {

StandUp::StandUp(const StandUpParams& params, const model::RobotDescription& robot, double physics_dt_s)
    : params_(params), q_stand_(robot.StandPose()), rate_("stand_up.period_s", params.period_s, physics_dt_s) {
  CheckParams(params_, "stand_up");
}

void StandUp::Reset(const RobotState& state) {
  q_start_ = state.q;
  t_start_s_ = state.time_s;
  tau_.setZero();
}

Vec12 StandUp::Update(const Tick& now, const RobotState& state) {
  if (!now.Due(rate_)) return tau_;
  const double s = std::clamp((state.time_s - t_start_s_) / params_.rise_time_s, 0.0, 1.0);
  const double b = s * s * (3.0 - 2.0 * s);
  for (int k = 0; k < kNumJoints; ++k) {
    const double q_goal = q_stand_[k];
    const double q_des = q_start_[k] + b * (q_goal - q_start_[k]);
    tau_[k] = params_.kp * (q_des - state.q[k]) - params_.kd * state.qd[k];
  }
  return tau_;
}

}  // namespace mmc::control
