#include "experiment/closed_loop.h"

#include "model/load.h"

namespace mmc::experiment {

ClosedLoop::ClosedLoop(const Scenario& s)
    : scenario_(s),
      nominal_(model::LoadScene(s.model, s.terrain)),
      plant_(nominal_.get(), s.load, s.actuator, s.plant, s.seed),
      loop_(s.plant.physics_dt_s),
      stand_up_(s.stand_up) {
  CheckParams(scenario_, "scenario '" + s.name + "'");
  if (s.motor_map.mode != "off" && s.controller != "locomotion") {
    throw ConfigError("scenario '" + s.name + "': field 'motor_map.mode' is '" + s.motor_map.mode +
                      "', which needs controller: locomotion (it is '" + s.controller + "')");
  }
  controller_model_ = model::CopyModel(nominal_.get());
  control::LocomotionParams loco_params = s.locomotion;
  if (s.controller_knows_load) {
    model::ApplyLoad(s.load, model::RobotIndex::Build(nominal_.get()), controller_model_.get());
    loco_params.mpc.mass_kg +=
        model::TotalMass(controller_model_.get()) - model::TotalMass(nominal_.get());
  }
  plant_.Reset(s.initial);
  plant_.ReadState(&truth_);
  state_ = truth_;
  if (s.estimator.type == "kalman") {
    kalman_ = std::make_unique<control::KalmanEstimator>(s.estimator.kalman);
    kalman_->Reset(truth_);
  }
  if (s.controller == "stand_up") {
    stand_up_.Reset(state_);
    loop_.AddTask("stand_up", stand_up_.period_s(),
                  [this](double) { plant_.SetTorqueCommand(stand_up_.Update(state_)); });
  } else if (s.controller == "locomotion") {
    loco_ = std::make_unique<control::LocomotionController>(controller_model_.get(), loco_params);
    loco_->Reset(state_);
    loop_.AddTask("mpc", loco_->mpc_period_s(), [this](double) { loco_->UpdateMpc(state_); });
    loop_.AddTask("wbic", loco_->wbic_period_s(), [this](double) { loco_->UpdateWbic(state_); });
    if (s.motor_map.mode != "off") {
      // before the leg controller, so that a lookup at the physics rate acts at once
      mm_ = std::make_unique<control::PitchMotorMap>(s.motor_map);
      loop_.AddTask("motor_map", mm_->period_s(),
                    [this](double) { mm_->Update(state_, &extra_f_B_); });
    }
    loop_.AddTask("leg", s.plant.physics_dt_s, [this](double) {
      plant_.SetTorqueCommand(loco_->LegTorque(state_, extra_f_B_));
    });
  }
}

void ClosedLoop::Step() {
  loop_.RunDue();
  plant_.Step();
  plant_.ReadState(&truth_);
  if (kalman_) {
    plant_.ReadSensors(&sensors_);
    std::array<bool, kNumLegs> stance;
    stance.fill(true);
    if (loco_) stance = loco_->SettledStance();
    kalman_->Update(sensors_, stance, scenario_.plant.physics_dt_s, &state_);
  } else {
    state_ = truth_;
  }
}

double ClosedLoop::HeightAboveGround() const {
  return truth_.p_WB.z() - model::TerrainHeight(scenario_.terrain, truth_.p_WB.x());
}

}  // namespace mmc::experiment
