// MIT's Cheetah-Software controller with a leg-force compensator beside it.
//
// Each tick, after MIT_Controller has run (its gait, convex MPC and WBC), and only in
// locomotion, the hook's per-leg force f_i (B, N, the foot on the ground) is added to
// LegControllerCommand::forceFeedForward of the legs MIT's gait has in stance; the leg
// controller then sends tau_i += J_i^T f_i. MIT's MPC and WBC do not know of it.
//
// Switch: the map acts while mmc_enable is 1 and it has not been switched off. The
// gamepad's B switches it off at once (the forces drop to zero that tick); A back on,
// from a reset of the hook. Outside locomotion it never acts. While it acts, its forces are
// drawn for MIT's simulator (map_display.h).
#pragma once

#include "MIT_Controller.hpp"
#include "MMC_Parameters.h"
#include "leg_force_hook.h"

class MMC_Controller : public MIT_Controller {
 public:
  // `hook` is not owned and may be null (then MIT's controller alone).
  explicit MMC_Controller(mmc_cs::LegForceHook* hook);

  void runController() override;
  // Sets the hook (not owned) before the controller starts.
  void setHook(mmc_cs::LegForceHook* hook) { hook_ = hook; }

  MMC_Parameters& mmcParameters() { return mmcParameters_; }
  // Whether the hook's forces were applied at the last tick.
  bool mapActive() const { return active_; }
  // What the stance legs got at the last tick (B, N; zero when not active).
  const double (&appliedForces() const)[4][3] { return f_B_; }
  // The hook's input at the last tick: MIT's estimate, once the controller has run.
  const mmc_cs::HookInput& hookInput() const { return in_; }
  // Whether RobotRunner has run the controller yet (it does once its start-up is over).
  bool running() const { return ticks_ > 0; }
  // MIT's FSM is in its locomotion state.
  bool inLocomotion() const;

 private:
  void FillHookInput();

  mmc_cs::LegForceHook* hook_;
  MMC_Parameters mmcParameters_;
  mmc_cs::HookInput in_;
  double f_B_[4][3] = {};
  long ticks_ = 0;
  bool active_ = false;
  bool switched_off_ = false;
  bool was_fr_stance_ = false;
  double fr_touchdown_s_ = -1.0;
};
