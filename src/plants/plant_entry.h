// A plant entry: the physics engine under the simulated robot. Each engine is a folder here
// holding one entry; registry.h lists them, and the scenario's `plant.engine` names one.
// The experiment layer asks the entry, never names it: which scenarios it refuses, what it
// can do, and the engine.
//
// An entry class P provides
//   using Params = ...;                   its scenario section's struct (Visit, defaults)
//   static constexpr const char* kName;   its name in `plant.engine` ("mujoco")
//   static constexpr const char* kSection;  its section's key at the top level, or nullptr
//   static constexpr Capabilities kCapabilities;
//   static void Check(Params&, const CheckSetup&);   throws ConfigError naming the field
//   static std::unique_ptr<sim::Engine> Make(const Params&, const BuildSetup&);
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <mujoco/mujoco.h>

#include "model/load.h"
#include "model/robot_description.h"
#include "model/scene.h"
#include "sim/actuator.h"
#include "sim/engine.h"
#include "sim/plant.h"

namespace mmc::plants {

// What an engine can do, as the rest of the run asks it.
struct Capabilities {
  bool checkpointable = true;  // its state can be saved and a run resumed
};

// The scenario's fields an engine may refuse, when the scenario is loaded. An engine's
// own relative paths are taken beside the scenario file (`dir`).
struct CheckSetup {
  std::string source;  // names the scenario in errors
  std::filesystem::path dir;
  std::string robot;   // the robot description, an absolute path
  const sim::ActuatorParams* actuator = nullptr;
  const model::TerrainParams* terrain = nullptr;
  double checkpoint_period_s = 0.0;
};

// What an engine is made from, for one run.
struct BuildSetup {
  std::string source;
  const mjModel* nominal = nullptr;  // the robot's model as written, compiled on the terrain
  const model::RobotDescription* robot = nullptr;
  const model::TerrainParams* terrain = nullptr;
  const model::LoadParams* load = nullptr;  // at t = 0
  const sim::ActuatorParams* actuator = nullptr;
  const sim::PlantParams* plant = nullptr;
  std::uint64_t seed = 1;
};

}  // namespace mmc::plants
