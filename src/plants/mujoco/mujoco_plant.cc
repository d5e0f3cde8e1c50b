#include "plants/mujoco/mujoco_plant.h"

#include "sim/mujoco_engine.h"

namespace mmc::plants {

std::unique_ptr<sim::Engine> MujocoPlant::Make(const Params&, const BuildSetup& setup) {
  return std::make_unique<sim::MujocoEngine>(setup.nominal, *setup.robot, *setup.load, *setup.actuator,
                                             setup.plant->physics_dt_s, setup.plant->contact_threshold_n);
}

}  // namespace mmc::plants
