// Swing legs: a Raibert-style footstep and a Bezier trajectory, re-planned every tick.
//
// Footstep, in W, for a foot of a hip at p_hip (the leg's first joint plus an outward
// offset, with the body's yaw only; h the robot's trotting height):
//   p_f = p_hip + v_des T_swing_left + 0.5 v T_stance + k_v (v - v_des) + 0.5 (h / g) (v x w_des)
// with the offset from p_hip clamped to +-max_offset in x and y, and z on the estimated
// ground. Trajectory with s the swing phase and b(s) = 3 s^2 - 2 s^3:
//   xy(s) = p0 + b(s) (p_f - p0)
//   z(s)  = z0 + b(2 s) h                         for s < 1/2, to the apex z0 + h
//         = z0 + h + b(2 s - 1) (z_f - z0 - h)    for s >= 1/2
// Velocities and accelerations are the exact time derivatives (T the swing duration).
#pragma once

#include <array>

#include "common/config.h"
#include "common/robot_state.h"
#include "control/estimator/ground_plane.h"
#include "control/gait/gait.h"
#include "model/robot_description.h"

namespace mmc::control {

struct SwingParams {
  double height_m = 0.06;          // apex above the lift-off point
  double k_v = 0.03;               // velocity-error feedback, s
  double max_offset_m = 0.3;       // footstep clamp around the hip
  double hip_outward_m = 0.065;    // lateral offset of the nominal foothold from the first joint

  template <class V>
  void Visit(V& v) {
    v("height_m", height_m, Range{0.0, 0.3}, kMeter);
    v("k_v", k_v, Range{0.0, 1.0}, kSecond);
    v("max_offset_m", max_offset_m, Range{0.0, 1.0}, kMeter);
    v("hip_outward_m", hip_outward_m, Range{-0.2, 0.2}, kMeter);
  }
};

struct FootTarget {
  Vec3 p = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();  // in W

  template <class A>
  void State(A& ar) {
    ar(p)(v)(a);
  }
};

class SwingPlanner {
 public:
  // `robot` must outlive the planner.
  SwingPlanner(const SwingParams& params, const model::RobotDescription& robot);

  void Reset(const RobotState& s);

  // Plans every leg for this tick. A leg that has just lifted off records its lift-off
  // point; v_des_W and yaw_rate are the body's commanded velocities.
  void Update(const RobotState& s, const GaitPhase& phase, const Vec3& v_des_W, double yaw_rate,
              const GroundPlane& ground);

  const FootTarget& target(int leg) const { return target_[leg]; }
  const Vec3& footstep(int leg) const { return footstep_[leg]; }

  template <class A>
  void State(A& ar) {
    ar(swinging_)(p0_)(footstep_)(target_);
  }

 private:
  SwingParams params_;
  const model::RobotDescription* robot_;
  std::array<bool, kNumLegs> swinging_{};
  LegVectors p0_ = ZeroLegVectors();
  LegVectors footstep_ = ZeroLegVectors();
  std::array<FootTarget, kNumLegs> target_{};
};

// The trajectory alone: position, velocity and acceleration at phase s in [0, 1].
FootTarget BezierSwing(const Vec3& p0, const Vec3& pf, double height_m, double s,
                       double duration_s);

}  // namespace mmc::control
