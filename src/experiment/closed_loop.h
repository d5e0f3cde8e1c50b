// One simulated robot under its controller: the nominal model (the controller's belief)
// and its description, the loaded plant, the estimator, the controller and the clock.
// Step() is one physics tick, in causal order: estimate -> controller -> plant. The run
// driver, the benchmarks, the viewer and the renderer all step it.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/clock.h"
#include "compensators/plugin.h"
#include "control/controller.h"
#include "control/estimator/kalman.h"
#include "control/locomotion/locomotion.h"
#include "experiment/scenario.h"
#include "model/mujoco_ptr.h"
#include "model/robot_description.h"
#include "model/scene.h"
#include "sim/plant.h"

namespace mmc::experiment {

class ClosedLoop {
 public:
  explicit ClosedLoop(const Scenario& s);

  // One physics step. A NaN or infinity in the estimate, the controller's stages, the
  // torques or the new state stops the loop instead: diverged() names where, and later
  // steps do nothing; truth() keeps the last finite state.
  void Step();

  struct Divergence {
    std::string component;  // estimate | mpc | wbic | compensator NAME | torques | state
    double time_s = 0.0;
  };
  const std::optional<Divergence>& diverged() const { return diverged_; }
  // Its state for a checkpoint, and back (common/state_io.h): the clock, the plant, the
  // estimator and the controller; a restored loop continues bit for bit.
  void SaveState(StateWriter& w) const;
  void RestoreState(StateReader& r);

  // A test hook: the next step's `component` (torques or state) becomes NaN.
  void InjectNonFiniteForTest(const std::string& component) { inject_ = component; }

  const Scenario& scenario() const { return scenario_; }
  const model::RobotDescription& robot() const { return robot_; }
  Tick now() const { return clock_.Now(); }
  double time_s() const { return clock_.Now().time_s; }
  // The state the controller saw at the last tick (estimated, or the truth in cheater mode).
  const RobotState& estimate() const { return estimate_; }
  // The simulator's true state now: for metrics, safety and logs.
  const RobotState& truth() const { return truth_; }
  sim::Plant& plant() { return plant_; }
  const sim::Plant& plant() const { return plant_; }
  // The controller, or null for none (passive).
  const control::Controller* controller() const { return controller_.get(); }
  // The locomotion controller, or null for the other controllers.
  control::LocomotionController* locomotion() { return loco_; }
  const control::LocomotionController* locomotion() const { return loco_; }
  // The plug-ins of the compensators the scenario switches on, in the registry's order.
  const std::vector<std::unique_ptr<compensators::Plugin>>& plugins() const { return plugins_; }
  // The compensators' summed forces after the safety stage, as applied at the last step
  // (per leg, B, N; zero without compensators).
  const LegVectors& compensation_f_B() const;

  // How many of the scenario's load events the plant has taken so far, and how many of
  // its pushes have started.
  int load_events_applied() const { return static_cast<int>(next_event_); }
  int push_events_started() const;

  // Torso height above the true terrain: for metrics and safety, never the controller.
  double HeightAboveGround() const { return truth_.p_WB.z() - terrain_.Height(truth_.p_WB.x()); }
  const model::TerrainProfile& terrain() const { return terrain_; }
  // The moment about the robot's COM of what the ground applied in the last step, and of
  // the forces the MPC planned about the COM it believes in (zero without an MPC); in B, N m.
  Vec3 GroundMoment_B() const;
  Vec3 PlannedMoment_B() const;

 private:
  void Estimate();
  // Puts on the torso the sum of the pushes acting at time t_s.
  void ApplyPushes(double t_s);
  // The scenario's locomotion backend's controller, with the compensators' plug-ins.
  std::unique_ptr<control::Controller> MakeLocomotion(const backends::Capabilities& backend);

  Scenario scenario_;
  model::LoadedRobot nominal_;        // the MJCF as written: the plant is built from it
  const model::RobotDescription& robot_ = nominal_.robot;
  model::ModelPtr controller_model_;  // what the controllers believe: nominal_, or the oracle's
  model::TerrainProfile terrain_;
  sim::Plant plant_;
  Clock clock_;
  RobotState estimate_, truth_;
  SensorData sensors_;
  std::unique_ptr<control::KalmanEstimator> kalman_;
  std::vector<std::unique_ptr<compensators::Plugin>> plugins_;
  std::unique_ptr<control::Controller> controller_;  // null: no torque (passive)
  control::LocomotionController* loco_ = nullptr;     // controller_, when it is ours
  std::vector<std::int64_t> event_steps_;            // the physics step of each load event
  std::size_t next_event_ = 0;
  std::optional<Divergence> diverged_;
  std::string inject_;                               // the test hook's component
};

}  // namespace mmc::experiment
