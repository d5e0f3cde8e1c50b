// A scenario: everything one run needs, loaded strictly from YAML with --set overrides,
// and saved back fully resolved next to the results.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "backends/registry.h"
#include "common/config.h"
#include "compensators/registry.h"
#include "control/estimator/kalman.h"
#include "control/locomotion/locomotion.h"
#include "control/stand_up/stand_up.h"
#include "model/load.h"
#include "model/robot_description.h"
#include "model/scene.h"
#include "plants/registry.h"
#include "sim/actuator.h"
#include "sim/plant.h"

namespace mmc::experiment {

// Ends a run when the robot has fallen. Checked every physics step once armed.
struct SafetyParams {
  double max_tilt_deg = 40.0;     // |roll| or |pitch| above this is a fall
  double min_height_m = 0.12;     // torso height above the ground below this is a fall
  double arm_after_s = 0.0;       // checks start here (a stand-up starts lying down)

  template <class V>
  void Visit(V& v) {
    v("max_tilt_deg", max_tilt_deg, Range{1.0, 180.0}, kDegree);
    v("min_height_m", min_height_m, Range{0.0, 1.0}, kMeter);
    v("arm_after_s", arm_after_s, Range{0.0, 1e4}, kScheduleSecond);
  }
};

// What the controller sees: the simulator's true state ("cheater mode", the default) or
// the linear Kalman filter on the IMU (plant.*_noise) and leg kinematics.
enum class EstimatorType { kGroundTruth, kKalman };
inline constexpr Names<EstimatorType, 2> kEstimatorTypeNames = {
    {{EstimatorType::kGroundTruth, "ground_truth"}, {EstimatorType::kKalman, "kalman"}}};

struct EstimatorParams {
  EstimatorType type = EstimatorType::kGroundTruth;
  control::KalmanParams kalman;

  template <class V>
  void Visit(V& v) {
    v("type", type, kEstimatorTypeNames);
    v.Section("kalman", kalman);
  }
};

struct LogParams {
  double period_s = 0.002;        // log.csv row period
  // steady-state metrics average over [this, end], which must hold one gait cycle
  double metrics_start_s = 0.0;
  double window_settle_s = 1.0;   // per on/off window of a compensator, skip this much
  // a load event's response has settled when |roll| and |pitch|, each averaged over the
  // last gait cycle, stay within this band for this long
  double settle_band_deg = 0.5;
  double settle_hold_s = 2.0;

  template <class V>
  void Visit(V& v) {
    v("period_s", period_s, Range{1e-5, 10.0}, Fixed(kSecond, "the log's rate"));
    v("metrics_start_s", metrics_start_s, Range{0.0, 1e5}, kScheduleSecond);
    v("window_settle_s", window_settle_s, Range{0.0, 1e5}, kScheduleSecond);
    v("settle_band_deg", settle_band_deg, Range{0.0, 90.0}, kDegree);
    v("settle_hold_s", settle_hold_s, Range{0.0, 1e5}, Fixed(kSecond, "a measurement's definition"));
  }
};

enum class ControllerType { kStandUp, kLocomotion, kPassive };
inline constexpr Names<ControllerType, 3> kControllerTypeNames = {{{ControllerType::kStandUp, "stand_up"},
                                                                   {ControllerType::kLocomotion, "locomotion"},
                                                                   {ControllerType::kPassive, "passive"}}};

struct Scenario {
  std::string name = "unnamed";
  // A named set of defaults under this file's fields (experiments/profiles/NAME.yaml):
  // paper (the paper's method as written) or tuned (this project's choices); "" none.
  std::string profile;
  std::uint64_t seed = 1;
  double duration_s = 5.0;
  std::string robot;               // robot YAML; relative to the scenario file; empty: shipped
  // The numbers below are the robot's own, or, when its YAML names the robot they were
  // tuned on (scale_from), scaled from that robot's to this one's (robot_scaling.h) as
  // the scenario is loaded; the resolved scenario holds the scaled numbers and false.
  bool scale_to_robot = true;
  ControllerType controller = ControllerType::kStandUp;
  // The oracle baseline: the controller's model carries the load too (and the MPC's mass
  // grows by the load's mass). Off, as it must be for every other run.
  bool controller_knows_load = false;
  sim::PlantParams plant;
  sim::ActuatorParams actuator;
  model::TerrainParams terrain;
  model::LoadParams load;
  // The plant's load changes during the run: each event's load replaces the one before,
  // at its time (increasing). The controller never sees them.
  std::vector<model::LoadEvent> load_events;
  // Pushes on the torso (increasing t_s; they may overlap). The controller is not told.
  std::vector<sim::PushEvent> push_events;
  sim::InitialPose initial;
  control::StandUpParams stand_up;
  control::LocomotionParams locomotion;
  backends::BackendParams backends;  // their sections (mit) sit at the top level
  plants::PlantSections plants;      // the engines' own sections, at the top level too
  compensators::CompensatorParams compensators;  // their sections sit at the top level
  EstimatorParams estimator;
  SafetyParams safety;
  LogParams log;
  // how often a run with an output folder saves a checkpoint of everything it would need
  // to continue (cheetah-mmc run --resume DIR), s of simulated time; 0: only when a
  // signal stops it
  double checkpoint_period_s = 0.0;
  // Where it was loaded from, for errors found after loading; not a field of the file.
  std::string source = "scenario";
  // The robot as its scaling compiled it, which a run copies rather than compiling it
  // again; null when the scenario was not scaled. Not a field of the file.
  struct Compiled {
    std::string robot, terrain;  // what it was compiled from: the path, the terrain's YAML
    model::LoadedRobot loaded;
  };
  std::shared_ptr<const Compiled> compiled_robot;

  template <class V>
  void Visit(V& v) {
    v("name", name);
    v("profile", profile);
    v("seed", seed);
    v("duration_s", duration_s, Range{0.0, 1e5}, kScheduleSecond);
    v("robot", robot);
    v("scale_to_robot", scale_to_robot);
    v("controller", controller, kControllerTypeNames);
    v("controller_knows_load", controller_knows_load);
    v.Section("plant", plant);
    v.Section("actuator", actuator);
    v.Section("terrain", terrain);
    v.Section("load", load);
    v.List("load_events", load_events);
    v.List("push_events", push_events);
    v.Section("initial", initial);
    v.Section("stand_up", stand_up);
    v.Section("locomotion", locomotion);
    backends.Visit(v);
    plants.Visit(v);
    compensators.Visit(v);
    v.Section("estimator", estimator);
    v.Section("safety", safety);
    v.Section("log", log);
    v("checkpoint_period_s", checkpoint_period_s, Range{0.0, 1e6}, kScheduleSecond);
  }
};

// Loads `path` strictly, after applying the overrides; resolves `model` to an absolute
// path. Throws ConfigError naming the file and field on any problem.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides);

// The same for scenario text; relative paths are taken from the working folder.
Scenario ParseScenario(const std::string& text, const std::string& source,
                       const std::vector<std::string>& overrides);

// The defaults with overrides only (for commands that need no scenario file).
Scenario DefaultScenario(const std::vector<std::string>& overrides);

// The scenario's robot compiled with its terrain: a copy of compiled_robot when that was
// compiled for the same robot and terrain, else compiled now.
model::LoadedRobot CompiledRobot(const Scenario& s);

// The capabilities of the backend that runs the scenario's controller: a locomotion
// backend's, or those of the project's own for the other controllers.
backends::Capabilities BackendCapabilities(const Scenario& s);

// The capabilities of the engine under the scenario's plant (plant.engine).
plants::Capabilities PlantCapabilities(const Scenario& s);

// Writes the fully resolved scenario.
void SaveScenario(const Scenario& s, const std::string& path);

// Writes the robot's parameters as resolved (its MJCF path absolute).
void SaveRobot(const model::RobotParams& r, const std::string& path);

}  // namespace mmc::experiment
