// The seam between MMC_Controller and a compensator of cheetah-mmc. No type of either
// project crosses it, so each side builds without the other's headers.
//
// Conventions are Cheetah-Software's: legs 0 FR, 1 FL, 2 HR, 3 HL; B the body frame
// (x forward, y left, z up) at the body origin; W the world frame (z up).
#pragma once

namespace mmc_cs {

struct HookInput {
  double time_s = 0.0;      // the controller's clock: ticks x dt_s, s
  double dt_s = 0.002;      // the controller's period, s
  double p_W[3] = {};       // body origin in W, m
  double v_W[3] = {};       // its velocity in W, m/s
  double R_WB[3][3] = {};   // body-to-world rotation, row-major
  double w_B[3] = {};       // body angular velocity in B, rad/s
  double p_BF[4][3] = {};   // feet relative to the body origin, in B, m
  bool stance[4] = {};      // the legs the controller's gait has in stance
  double gait_period_s = 0.0;  // the gait cycle, measured between FR touchdowns; 0 until known
  double cycle_phase = 0.0;    // time since FR's last touchdown over the cycle, [0, 1)
  double v_cmd[3] = {};        // the command: forward, left (m/s), yaw rate (rad/s)
};

class LegForceHook {
 public:
  virtual ~LegForceHook() = default;
  // Before the first Compute, and whenever the map is switched back on.
  virtual void Reset(const HookInput& in) = 0;
  // Per leg, in B, the force the foot applies to the ground, N; used on stance legs only.
  // Called once per controller tick while the robot is in locomotion.
  virtual void Compute(const HookInput& in, double f_B[4][3]) = 0;
};

}  // namespace mmc_cs
