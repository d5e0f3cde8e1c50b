// The robot's motor model (its robot YAML's `motor` section), applied by the plant to
// every commanded joint torque, capped at the limit its MJCF actuator declares.
//
// ideal: tau = clamp(tau_cmd, -tau_cap, tau_cap).
// bldc, for a joint with gear ratio G, a command tau_cmd and speed qd (rad/s):
//   i_des = tau_cmd / (G k_t),            k_t = 1.5 KT   (torque per amp, three phases)
//   V     = clamp(i_des R + k_e G qd, -V_bat, V_bat),   k_e = 2 KT (back-EMF)
//   tau   = clamp(G k_t (V - k_e G qd) / R, -tau_cap, tau_cap)
// so the torque available falls to zero at qd = V_bat / (k_e G): for the Mini Cheetah
// 40 rad/s at ab/ad and hip, 25.7 rad/s at the knee, as published. Joint damping and dry
// friction are in the MJCF, not here.
#pragma once

#include <array>

#include "common/config.h"
#include "common/types.h"
#include "model/robot_params.h"

namespace mmc::sim {

// The scenario's side: whether the motor model runs at all.
struct ActuatorParams {
  bool enabled = true;               // false: commands pass through, capped only

  template <class V>
  void Visit(V& v) {
    v("enabled", enabled);
  }
};

class ActuatorModel {
 public:
  // `torque_cap_nm`: each joint's limit, N m at the joint (the robot description's).
  ActuatorModel(const ActuatorParams& params, const model::MotorParams& motor, const Vec12& torque_cap_nm);

  // The torque in N m that the motor of joint k (0..11, torso outwards per leg) delivers
  // for a command tau_cmd at joint speed qd.
  double Torque(int k, double tau_cmd, double qd) const;

 private:
  bool back_emf_;                    // enabled and a bldc model
  model::MotorParams motor_;
  Vec12 cap_;
};

}  // namespace mmc::sim
