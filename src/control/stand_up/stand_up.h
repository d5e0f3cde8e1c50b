// Stand-up: joint PD from the starting pose to the robot's stand posture, then hold.
//   q_des(t) = q0 + b(t / T) (q_stand - q0),  b(s) = 3 s^2 - 2 s^3 clamped to [0, 1]
//   tau      = kp (q_des - q) - kd qd                       (per joint, N m)
#pragma once

#include <array>

#include "common/config.h"
#include "common/robot_state.h"
#include "control/controller.h"
#include "model/robot_description.h"

namespace mmc::control {

struct StandUpParams {
  double period_s = 0.002;        // 500 Hz
  double kp = 80.0;               // N m / rad
  double kd = 1.0;                // N m s / rad
  double rise_time_s = 1.0;       // T: time to reach the stand posture

  template <class V>
  void Visit(V& v) {
    v("period_s", period_s, Range{1e-4, 0.1}, kRateSecond);
    v("kp", kp, Range{0.0, 1e5}, kNewtonMeterPerRadian);
    v("kd", kd, Range{0.0, 1e4}, kNewtonMeterSecondPerRadian);
    v("rise_time_s", rise_time_s, Range{0.01, 60.0}, kSecond);
  }
};

class StandUp final : public WithState<StandUp, Controller> {
 public:
  StandUp(const StandUpParams& params, const model::RobotDescription& robot, double physics_dt_s);

  // Latches the starting joint angles; the ramp starts at state.time_s.
  void Reset(const RobotState& state) override;
  // Recomputes the torque every period_s, and holds it in between.
  Vec12 Update(const Tick& now, const RobotState& state) override;
  std::unique_ptr<Controller> Clone() const override { return std::make_unique<StandUp>(*this); }

  template <class A>
  void State(A& ar) {
    ar(q_start_)(tau_)(t_start_s_);
  }

 private:
  StandUpParams params_;
  Vec12 q_stand_;
  Rate rate_;
  Vec12 q_start_ = Vec12::Zero();
  Vec12 tau_ = Vec12::Zero();
  double t_start_s_ = 0.0;
};

}  // namespace mmc::control
