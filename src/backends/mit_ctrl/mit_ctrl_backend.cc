#include "backends/mit_ctrl/mit_ctrl_backend.h"

#include <utility>

#include "backends/mit/mit_backend.h"

namespace mmc::backends {

void MitCtrlBackend::Check(Params& p, const CheckSetup& setup) {
  CheckMitStack(p.schedule,
                {{&p.robot_parameters, "mit_ctrl.robot_parameters"}, {&p.user_parameters, "mit_ctrl.user_parameters"}},
                setup, kName);
}

std::unique_ptr<control::Controller> MitCtrlBackend::Make(const Params& p, const BuildSetup& setup,
                                                          control::CompensatorStack stack) {
  return mit::MakeMitCtrlLocomotion(*setup.robot, p, *setup.locomotion, setup.ground_truth_estimate, setup.sensors,
                                    setup.truth, std::move(stack), setup.physics_dt_s, setup.source);
}

}  // namespace mmc::backends
