// The Mini Cheetah's motor model, applied by the plant to every commanded joint torque.
//
// For a joint with gear ratio G, a command tau_cmd and speed qd (rad/s):
//   i_des = tau_cmd / (G k_t),            k_t = 1.5 KT   (torque per amp, three phases)
//   V     = clamp(i_des R + k_e G qd, -V_bat, V_bat),   k_e = 2 KT (back-EMF)
//   tau   = clamp(G k_t (V - k_e G qd) / R, -tau_cap, tau_cap)
// so the torque available falls to zero at qd = V_bat / (k_e G): 40 rad/s at ab/ad and
// hip, 25.7 rad/s at the knee, as published. Joint damping and dry friction are in the
// MJCF, not here.
#pragma once

#include <array>

#include "common/config.h"

namespace mmc::sim {

struct ActuatorParams {
  bool enabled = true;               // false: commands pass through, capped only
  std::array<double, 3> gear_ratio = {6.0, 6.0, 9.33};       // ab/ad, hip, knee
  std::array<double, 3> torque_cap_nm = {17.0, 17.0, 26.0};  // joint-side caps
  double kt = 0.05;                  // N m / A, per phase
  double resistance_ohm = 0.173;
  double battery_v = 24.0;

  template <class V>
  void Visit(V& v) {
    v("enabled", enabled);
    v("gear_ratio", gear_ratio, Range{0.1, 100.0});
    v("torque_cap_nm", torque_cap_nm, Range{0.0, 200.0});
    v("kt", kt, Range{1e-4, 1.0});
    v("resistance_ohm", resistance_ohm, Range{1e-4, 10.0});
    v("battery_v", battery_v, Range{1.0, 100.0});
  }
};

class ActuatorModel {
 public:
  explicit ActuatorModel(const ActuatorParams& params);

  // The joint torque in N m that the motor of joint type j (0 ab/ad, 1 hip, 2 knee)
  // delivers for a command tau_cmd at joint speed qd.
  double Torque(int j, double tau_cmd, double qd) const;

  const ActuatorParams& params() const { return params_; }

 private:
  ActuatorParams params_;
};

}  // namespace mmc::sim
