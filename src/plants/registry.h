// Every plant engine: one entry each (its folder's header and its place in the list). A
// new engine is a new folder beside these, holding its entry (plant_entry.h), and one line
// here.
#pragma once

#include "plants/mit/mit_plant.h"
#include "plants/mujoco/mujoco_plant.h"
#include "plants/plant_registry.h"

namespace mmc::plants {

using Registry = PlantRegistry<MujocoPlant,
                               MitPlant>;
using PlantSections = Registry::Params;

}  // namespace mmc::plants
