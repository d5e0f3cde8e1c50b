// The `mit_ctrl` backend: MIT's controller with the motor map beside it as the robot runs
// it, an `mmc_ctrl m s` in its own process, which this run hosts over Cheetah-Software's
// shared memory as MIT's simulator does (mit/mit_locomotion.h). It refuses what the `mit`
// backend refuses, and the scenario's compensators: the map's settings are mmc_ctrl's own
// parameter file. Its section is the scenario's `mit_ctrl`.
#pragma once

#include <memory>

#include "backends/backend.h"
#include "control/compensation/compensator_stack.h"
#include "mit/mit_locomotion.h"

namespace mmc::backends {

struct MitCtrlBackend {
  using Params = mit::MitCtrlParams;
  static constexpr const char* kName = "mit_ctrl";
  static constexpr const char* kSection = "mit_ctrl";
  static constexpr Capabilities kCapabilities{.checkpointable = false,
                                              .own_estimator = true,
                                              .compensator_tick_s = mit::kMitTickS,
                                              .compensator_uses = 0,
                                              .runs_compensators = false};

  static double WalkingFromS(const Params& p) { return p.schedule.walk_at_s; }
  static void Check(Params& p, const CheckSetup& setup);
  static std::unique_ptr<control::Controller> Make(const Params& p, const BuildSetup& setup,
                                                   control::CompensatorStack stack);
};

}  // namespace mmc::backends
