// The `mit` plant: MIT's simulator dynamics (mit/mit_engine.h), the simulator the paper's
// figures come from. It carries MIT's own Mini Cheetah model, so it runs the shipped Mini
// Cheetah only; its ground has one friction, so no patches; its motors are
// MIT's actuator model, so the motor model stays on; its contact solver's state cannot be
// saved, so no checkpoints. Each is refused when the scenario is loaded. Its section is
// the scenario's `mit_plant`.
#pragma once

#include <memory>

#include "mit/mit_engine.h"
#include "plants/plant_entry.h"

namespace mmc::plants {

struct MitPlant {
  using Params = mit::MitPlantParams;
  static constexpr const char* kName = "mit";
  static constexpr const char* kSection = "mit_plant";
  static constexpr Capabilities kCapabilities{.checkpointable = false};

  static void Check(Params& p, const CheckSetup& setup);
  static std::unique_ptr<sim::Engine> Make(const Params& p, const BuildSetup& setup);
};

}  // namespace mmc::plants
