#include "experiment/closed_loop.h"

#include <cmath>

#include "control/stand_up/stand_up.h"
#include "model/load.h"

namespace mmc::experiment {

ClosedLoop::ClosedLoop(const Scenario& s)
    : scenario_(s),
      nominal_(model::LoadRobot(s.robot, s.terrain)),
      controller_model_(model::CopyModel(nominal_.model.get())),
      terrain_(s.terrain),
      plant_(nominal_.model.get(), robot_, s.load, s.actuator, s.plant, s.seed),
      clock_(s.plant.physics_dt_s) {
  CheckParams(scenario_, "scenario '" + s.name + "'");
  if (s.compensators.motor_map.mode != "off" && s.controller != "locomotion") {
    throw ConfigError("scenario '" + s.name + "': field 'motor_map.mode' is '" +
                      s.compensators.motor_map.mode + "', which needs controller: locomotion (it is '" +
                      s.controller + "')");
  }
  for (const model::LoadEvent& e : s.load_events) {
    event_steps_.push_back(std::llround(e.t_s / s.plant.physics_dt_s));
  }
  plant_.Reset(s.initial);
  plant_.ReadState(&truth_);
  estimate_ = truth_;
  if (s.estimator.type == "kalman") {
    kalman_ = std::make_unique<control::KalmanEstimator>(s.estimator.kalman, robot_);
    kalman_->Reset(truth_);
  }
  const double dt = s.plant.physics_dt_s;
  if (s.controller == "stand_up") {
    controller_ = std::make_unique<control::StandUp>(s.stand_up, robot_, dt);
  } else if (s.controller == "locomotion") {
    control::MpcBody body = control::MpcBodyFor(robot_, s.locomotion.friction_mu);
    if (s.controller_knows_load) {
      // the oracle: the controller's model carries the load; the MPC its mass, its COM and
      // the inertia it adds about the COM in the stand pose (the diagonal the MPC keeps)
      model::ApplyLoad(s.load, robot_, controller_model_.get());
      body.mass_kg += model::TotalMass(controller_model_.get()) - model::TotalMass(nominal_.model.get());
      Mat3 loaded, unloaded;
      Vec3 com_unloaded;
      model::WholeBodyInertia(controller_model_.get(), robot_.index, robot_.StandPose(), &body.com_B, &loaded);
      model::WholeBodyInertia(nominal_.model.get(), robot_.index, robot_.StandPose(), &com_unloaded, &unloaded);
      body.inertia_B += (loaded - unloaded).diagonal();
    }
    auto loco = std::make_unique<control::LocomotionController>(
        controller_model_.get(), robot_, s.locomotion, body,
        control::MakeCompensators(s.compensators), dt);
    loco_ = loco.get();
    controller_ = std::move(loco);
  }
  if (controller_) controller_->Reset(estimate_);
}

void ClosedLoop::Step() {
  const Tick now = clock_.Now();
  // the plant's load changes at its events' steps; the controller is not told
  while (next_event_ < event_steps_.size() && now.index >= event_steps_[next_event_]) {
    plant_.SetLoad(scenario_.load_events[next_event_].load);
    ++next_event_;
  }
  // what the controller believes: the estimate from the last sensor reading
  Estimate();
  // the controller's tick: every stage whose rate is due now
  plant_.SetTorqueCommand(controller_ ? controller_->Update(now, estimate_) : Vec12::Zero());
  // the plant: motor model and physics
  plant_.Step();
  clock_.Advance();
  plant_.ReadState(&truth_);
}

void ClosedLoop::Estimate() {
  if (!kalman_) {
    estimate_ = truth_;
    return;
  }
  // the filter starts at the initial state, then follows each step's sensors
  if (clock_.Now().index == 0) return;
  plant_.ReadSensors(&sensors_);
  const auto trusted = controller_ ? controller_->TrustedFeet() : std::array<bool, kNumLegs>{true, true, true, true};
  kalman_->Update(sensors_, trusted, scenario_.plant.physics_dt_s, &estimate_);
}

}  // namespace mmc::experiment
