#include "plants/mit/mit_plant.h"

#include <string>

#include "common/config.h"
#include "mit/conventions.h"

namespace mmc::plants {

void MitPlant::Check(Params&, const CheckSetup& setup) {
  const auto refuse = [&](const std::string& field, const std::string& why) {
    throw ConfigError(setup.source + ": field '" + field + "' " + why + " with plant.engine: mit");
  };
  if (!mit::IsMitsRobot(setup.robot)) {
    refuse("robot", "must be the shipped Mini Cheetah (MIT's simulator carries its own model of it)");
  }
  if (!setup.terrain->patches.empty()) refuse("terrain.patches", "must be empty (MIT's ground has one friction)");
  if (!setup.actuator->enabled) refuse("actuator.enabled", "must be true (MIT's actuator model is part of its plant)");
  if (setup.checkpoint_period_s > 0.0) refuse("checkpoint_period_s", "must be 0 (MIT's simulator cannot be saved)");
}

std::unique_ptr<sim::Engine> MitPlant::Make(const Params& p, const BuildSetup& setup) {
  mit::MitEngineSetup s;
  s.source = setup.source;
  s.nominal = setup.nominal;
  s.robot = setup.robot;
  s.load = setup.load;
  s.physics_dt_s = setup.plant->physics_dt_s;
  s.contact_threshold_n = setup.plant->contact_threshold_n;
  s.terrain = setup.terrain;
  s.seed = setup.seed;
  return mit::MakeMitEngine(p, s);
}

}  // namespace mmc::plants
