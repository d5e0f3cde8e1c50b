// The `mujoco` plant: MuJoCo on the robot's own MJCF, compiled with the scenario's
// terrain (sim/mujoco_engine.h). It runs every scenario; it has no section of its own.
#pragma once

#include <memory>

#include "plants/plant_entry.h"

namespace mmc::plants {

struct MujocoPlant {
  struct Params {
    template <class V>
    void Visit(V&) {}
  };
  static constexpr const char* kName = "mujoco";
  static constexpr const char* kSection = nullptr;
  static constexpr Capabilities kCapabilities{};

  static void Check(Params&, const CheckSetup&) {}
  static std::unique_ptr<sim::Engine> Make(const Params&, const BuildSetup& setup);
};

}  // namespace mmc::plants
