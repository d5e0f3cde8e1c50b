// One simulated robot under its controller: the nominal model (the controller's
// belief), the loaded plant, the controllers and the multi-rate loop that drives them.
// The runner, the benchmarks, the viewer and the renderer all run it.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "control/estimator/kalman.h"
#include "control/locomotion/locomotion.h"
#include "control/stand_up/stand_up.h"
#include "experiment/scenario.h"
#include "model/mujoco_ptr.h"
#include "sim/plant.h"
#include "sim/scheduler.h"

namespace mmc::experiment {

class ClosedLoop {
 public:
  explicit ClosedLoop(const Scenario& s);

  // Adds a task that runs after the controllers' tasks of the same tick.
  void AddTask(std::string name, double period_s, sim::MultiRateLoop::Task task) {
    loop_.AddTask(std::move(name), period_s, std::move(task));
  }

  // One physics step: the tasks due now, then the plant, then the estimator.
  void Step();

  // The state the controllers see (estimated, or the truth in cheater mode).
  const RobotState& state() const { return state_; }
  // The simulator's true state: for metrics, safety and logs.
  const RobotState& truth() const { return truth_; }
  sim::Plant& plant() { return plant_; }
  const sim::Plant& plant() const { return plant_; }
  // The locomotion controller, or null for the other controllers.
  control::LocomotionController* locomotion() { return loco_.get(); }
  const control::LocomotionController* locomotion() const { return loco_.get(); }

  // The motor map, or null when motor_map.mode is off.
  control::PitchMotorMap* motor_map() { return mm_.get(); }
  const control::PitchMotorMap* motor_map() const { return mm_.get(); }

  // A force per leg in B (the force the foot applies), added on stance legs by the
  // leg controller every physics step: the motor map's channel.
  LegVectors& extra_force_B() { return extra_f_B_; }
  const LegVectors& extra_force_B() const { return extra_f_B_; }

  // Torso height above the true terrain: for metrics and safety, never the controller.
  double HeightAboveGround() const;

 private:
  Scenario scenario_;
  model::ModelPtr nominal_;      // the MJCF as written: the plant is built from it
  model::ModelPtr controller_model_;  // what the controllers believe: nominal_, or the oracle's
  sim::Plant plant_;
  sim::MultiRateLoop loop_;
  RobotState state_, truth_;
  SensorData sensors_;
  std::unique_ptr<control::KalmanEstimator> kalman_;
  control::StandUp stand_up_;
  std::unique_ptr<control::LocomotionController> loco_;
  std::unique_ptr<control::PitchMotorMap> mm_;
  LegVectors extra_f_B_ = ZeroLegVectors();
};

}  // namespace mmc::experiment
