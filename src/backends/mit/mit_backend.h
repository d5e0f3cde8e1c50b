// The `mit` backend: MIT's Cheetah-Software controller (mit/mit_locomotion.h) with the
// compensators behind MMC_Controller's hook. What it cannot do here, it refuses when the
// scenario is loaded: any gait but MIT's trot, our mpc_only mode, the oracle, checkpoints,
// a robot but the shipped Mini Cheetah, and measurements before it walks. Its section is
// the scenario's `mit`.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "backends/backend.h"
#include "control/compensation/compensator_stack.h"
#include "mit/mit_locomotion.h"

namespace mmc::backends {

struct MitBackend {
  using Params = mit::MitParams;
  static constexpr const char* kName = "mit";
  static constexpr const char* kSection = "mit";
  // MIT's controller keeps its state in globals and runs its own estimator; the
  // compensators run inside its 2 ms tick and give per-leg forces, with the nominal body
  static constexpr Capabilities kCapabilities{.checkpointable = false,
                                              .own_estimator = true,
                                              .compensator_tick_s = mit::kMitTickS,
                                              .compensator_uses = control::kReadsBodyModel};

  static double WalkingFromS(const Params& p) { return p.schedule.walk_at_s; }
  static void Check(Params& p, const CheckSetup& setup);
  static std::unique_ptr<control::Controller> Make(const Params& p, const BuildSetup& setup,
                                                   control::CompensatorStack stack);
};

// The refusals of MIT's stack, in-process or not (backend `name`, whose section holds
// `schedule`): its trot only, no oracle, no checkpoint, a schedule that stands before it
// walks with the measurements and the safety stage after, the map switch's presses in
// time order, the Mini Cheetah only. `files` (a parameter file and its field) are taken
// beside the scenario and must be readable.
void CheckMitStack(const mit::MitSchedule& schedule, const std::vector<std::pair<std::string*, std::string>>& files,
                   const CheckSetup& setup, const std::string& name);

}  // namespace mmc::backends
