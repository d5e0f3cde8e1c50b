#include "experiment/closed_loop.h"

namespace mmc::experiment {

ClosedLoop::ClosedLoop(const Scenario& s)
    : scenario_(s),
      nominal_(model::LoadScene(s.model, s.terrain)),
      plant_(nominal_.get(), s.load, s.actuator, s.plant),
      loop_(s.plant.physics_dt_s),
      stand_up_(s.stand_up) {
  CheckParams(scenario_, "scenario '" + s.name + "'");
  plant_.Reset(s.initial);
  plant_.ReadState(&state_);
  if (s.controller == "stand_up") {
    stand_up_.Reset(state_);
    loop_.AddTask("stand_up", stand_up_.period_s(),
                  [this](double) { plant_.SetTorqueCommand(stand_up_.Update(state_)); });
  } else if (s.controller == "locomotion") {
    loco_ = std::make_unique<control::LocomotionController>(nominal_.get(), s.locomotion);
    loco_->Reset(state_);
    loop_.AddTask("mpc", loco_->mpc_period_s(), [this](double) { loco_->UpdateMpc(state_); });
    loop_.AddTask("wbic", loco_->wbic_period_s(), [this](double) { loco_->UpdateWbic(state_); });
    loop_.AddTask("leg", s.plant.physics_dt_s, [this](double) {
      plant_.SetTorqueCommand(loco_->LegTorque(state_, extra_f_B_));
    });
  }
}

void ClosedLoop::Step() {
  loop_.RunDue();
  plant_.Step();
  plant_.ReadState(&state_);
}

double ClosedLoop::HeightAboveGround() const {
  return state_.p_WB.z() - model::TerrainHeight(scenario_.terrain, state_.p_WB.x());
}

}  // namespace mmc::experiment
