#include "backends/ours/ours_backend.h"

#include "control/locomotion/locomotion.h"
#include "model/load.h"

namespace mmc::backends {

std::unique_ptr<control::Controller> OursBackend::Make(const Params&, const BuildSetup& setup,
                                                       control::CompensatorStack stack) {
  const model::RobotDescription& robot = *setup.robot;
  control::BodyModel body = control::BodyModelFor(robot, setup.locomotion->friction_mu);
  if (setup.controller_knows_load) {
    // the MPC keeps the inertia's diagonal
    model::ApplyLoad(*setup.load, robot, setup.controller_model);
    body.mass_kg += model::TotalMass(setup.controller_model) - model::TotalMass(setup.nominal);
    Mat3 loaded, unloaded;
    Vec3 com_unloaded;
    model::WholeBodyInertia(setup.controller_model, robot.index, robot.StandPose(), &body.com_B, &loaded);
    model::WholeBodyInertia(setup.nominal, robot.index, robot.StandPose(), &com_unloaded, &unloaded);
    body.inertia_B += (loaded - unloaded).diagonal();
  }
  return std::make_unique<control::LocomotionController>(setup.controller_model, robot, *setup.locomotion, body,
                                                         std::move(stack), setup.physics_dt_s);
}

}  // namespace mmc::backends
