// The backend and the plant in a build without Cheetah-Software.
#include "common/config.h"
#include "mit/mit_engine.h"
#include "mit/mit_locomotion.h"

namespace mmc::mit {

std::unique_ptr<control::Controller> MakeMitLocomotion(const model::RobotDescription&, const MitParams&,
                                                       const control::LocomotionParams&, bool,
                                                       const SensorData*, const RobotState*,
                                                       control::CompensatorStack, double,
                                                       const std::string& source) {
  throw ConfigError(source +
                    ": field 'locomotion.backend': 'mit' needs a build with MIT's Cheetah-Software "
                    "(cmake -DMMC_CHEETAH_SOFTWARE=ON; docs/MIT_BACKEND.md)");
}

std::unique_ptr<control::Controller> MakeMitCtrlLocomotion(const model::RobotDescription&, const MitCtrlParams&,
                                                           const control::LocomotionParams&, bool,
                                                           const SensorData*, const RobotState*,
                                                           control::CompensatorStack, double,
                                                           const std::string& source) {
  throw ConfigError(source +
                    ": field 'locomotion.backend': 'mit_ctrl' needs a build with MIT's Cheetah-Software "
                    "(cmake -DMMC_CHEETAH_SOFTWARE=ON; docs/MIT_BACKEND.md)");
}

std::unique_ptr<sim::Engine> MakeMitEngine(const MitPlantParams&, const MitEngineSetup& setup) {
  throw ConfigError(setup.source +
                    ": field 'plant.engine': 'mit' needs a build with MIT's Cheetah-Software "
                    "(cmake -DMMC_CHEETAH_SOFTWARE=ON; docs/MIT_BACKEND.md)");
}

}  // namespace mmc::mit
