// A locomotion backend: whose stack turns the estimate into joint torques, with the
// compensators beside it. Each backend is a folder here holding one entry; registry.h lists
// them, and the scenario's `locomotion.backend` names one. The experiment layer asks the
// entry, never names it: which scenarios it refuses, what it can do, and the controller.
//
// An entry class B provides
//   using Params = ...;                   its scenario section's struct (Visit, defaults)
//   static constexpr const char* kName;   its name in `locomotion.backend` ("ours")
//   static constexpr const char* kSection;  its section's key at the top level, or nullptr
//   static constexpr Capabilities kCapabilities;
//   static double WalkingFromS(const Params&);   when the controller starts to walk, s
//   static void Check(Params&, const CheckSetup&);   throws ConfigError naming the field
//   static std::unique_ptr<control::Controller> Make(const Params&, const BuildSetup&,
//                                                    control::CompensatorStack);
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <mujoco/mujoco.h>

#include "common/robot_state.h"
#include "common/sensors.h"
#include "control/controller.h"
#include "control/locomotion/locomotion.h"
#include "model/load.h"
#include "model/robot_description.h"

namespace mmc::backends {

// What a backend can do, as the rest of the run asks it.
struct Capabilities {
  bool checkpointable = true;   // its state can be saved and a run resumed
  bool own_estimator = false;   // it reads the sensors itself (the scenario's estimator is unused)
  // the compensators' tick, s (0: every physics step); their periods must be whole ticks
  double compensator_tick_s = 0.0;
  // the control::Uses flags it can serve beyond per-leg forces
  std::uint32_t compensator_uses = ~std::uint32_t{0};
  // it runs the scenario's compensators (else they run in the controller's own process)
  bool runs_compensators = true;
};

// The scenario's fields a backend may refuse, when the scenario is loaded. A backend's
// own relative paths are taken beside the scenario file (`dir`).
struct CheckSetup {
  std::string source;                                 // names the scenario in errors
  std::filesystem::path dir;                          // the scenario file's folder
  std::string robot;                                  // the robot description, an absolute path
  const control::LocomotionParams* locomotion = nullptr;
  bool controller_knows_load = false;
  double checkpoint_period_s = 0.0;
  double safety_arm_after_s = 0.0;
  double metrics_start_s = 0.0;
};

// What a backend builds its controller from, for one run.
struct BuildSetup {
  std::string source;
  const model::RobotDescription* robot = nullptr;
  const control::LocomotionParams* locomotion = nullptr;
  double physics_dt_s = 0.0;
  // the nominal model and the controller's copy of it, which the oracle loads
  const mjModel* nominal = nullptr;
  mjModel* controller_model = nullptr;
  bool controller_knows_load = false;
  const model::LoadParams* load = nullptr;  // the plant's load at t = 0: the oracle's only
  // for a backend with its own estimator: the sensors each step and the true state (its
  // cheater mode reads the truth), both outliving the controller
  bool ground_truth_estimate = true;
  const SensorData* sensors = nullptr;
  const RobotState* truth = nullptr;
};

}  // namespace mmc::backends
