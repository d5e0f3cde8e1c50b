#include "experiment/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "common/atomic_file.h"
#include "common/resources.h"
#include "experiment/robot_scaling.h"
#include "model/robot_description.h"

namespace mmc::experiment {
namespace {

std::string ProfileNames() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(DataPath("experiments/profiles"))) {
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The terrain as text: what a compiled robot's scene was built from.
std::string TerrainYaml(const model::TerrainParams& terrain) {
  YAML::Emitter out;
  out << SaveParams(terrain);
  return out.c_str();
}

// `over` written onto a deep copy of `base`: maps merge key by key, anything else replaces.
YAML::Node Merged(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : over) {
    if (!kv.first.IsScalar()) {  // no field: the strict reader names it
      out.force_insert(kv.first, YAML::Clone(kv.second));
      continue;
    }
    const std::string key = kv.first.as<std::string>();
    out[key] = out[key] ? Merged(out[key], kv.second) : YAML::Clone(kv.second);
  }
  return out;
}

// A named profile (experiments/profiles/NAME.yaml) under the scenario's own fields. A
// profile may name the profile it builds on; `chain` holds the names seen, for cycles.
YAML::Node WithProfile(const YAML::Node& root, const std::string& source, std::vector<std::string> chain = {}) {
  const YAML::Node name = root["profile"];
  if (!name) return root;
  std::string profile;
  try {
    profile = name.as<std::string>();
  } catch (const YAML::Exception&) {
    throw ConfigError(source + ": field 'profile' must be a name");
  }
  if (profile.empty()) return root;
  const std::string path = DataPath("experiments/profiles/" + profile + ".yaml");
  // a name, not a path; one too long for the file system is no profile either
  std::error_code unreadable;
  if (profile.find('/') != std::string::npos || !std::filesystem::is_regular_file(path, unreadable)) {
    throw ConfigError(source + ": field 'profile': no profile '" + profile + "' (" + path +
                      "); allowed: " + ProfileNames());
  }
  if (std::find(chain.begin(), chain.end(), profile) != chain.end()) {
    std::string cycle;
    for (const std::string& n : chain) cycle += n + " -> ";
    throw ConfigError(source + ": field 'profile': the profiles name each other in a cycle (" + cycle + profile + ")");
  }
  chain.push_back(profile);
  return Merged(WithProfile(LoadYamlFile(path), path, chain), root);
}

// plant.profile: realistic's fields under the plant section's own.
YAML::Node WithPlantProfile(const YAML::Node& root, const std::string& source) {
  const YAML::Node plant = root["plant"];
  if (!plant || !plant.IsMap() || !plant["profile"]) return root;
  const sim::PlantProfile profile = ValueOf(plant["profile"].as<std::string>(""), sim::kPlantProfileNames,
                                            source + ": field 'plant.profile'");
  if (profile == sim::PlantProfile::kIdeal) return root;
  // the delays are whole physics steps: of the step this plant takes
  double dt_s = sim::PlantParams{}.physics_dt_s;
  try {
    if (plant["physics_dt_s"]) dt_s = plant["physics_dt_s"].as<double>();
  } catch (const YAML::Exception&) {
    return root;  // not a number: the strict reader names it
  }
  if (!(dt_s >= 1e-5 && dt_s <= 0.005)) return root;  // out of range: the strict reader says so
  YAML::Node out = YAML::Clone(root);
  out["plant"] = Merged(SaveParams(sim::RealisticPlant(dt_s)), plant);
  return out;
}

// What the scenario's backend (for the locomotion controller) and plant engine refuse.
void CheckEntries(const std::string& source, const std::filesystem::path& dir, Scenario* scenario) {
  Scenario& s = *scenario;
  if (s.controller == ControllerType::kLocomotion) {
    backends::CheckSetup check;
    check.source = source;
    check.dir = dir;
    check.robot = s.robot;
    check.locomotion = &s.locomotion;
    check.controller_knows_load = s.controller_knows_load;
    check.checkpoint_period_s = s.checkpoint_period_s;
    check.safety_arm_after_s = s.safety.arm_after_s;
    check.metrics_start_s = s.log.metrics_start_s;
    backends::Registry::Check(s.locomotion.backend, s.backends, check);
  }
  plants::CheckSetup check;
  check.source = source;
  check.dir = dir;
  check.robot = s.robot;
  check.actuator = &s.actuator;
  check.terrain = &s.terrain;
  check.checkpoint_period_s = s.checkpoint_period_s;
  plants::Registry::Check(s.plant.engine, s.plants, check);
}

Scenario FromYaml(YAML::Node root, const std::string& source,
                  const std::vector<std::string>& overrides, const std::filesystem::path& dir) {
  if (root.IsNull()) {
    throw ConfigError(source + ": the scenario is empty; a scenario is a map of fields, e.g. "
                      "'controller: locomotion' (cheetah-mmc info lists the defaults)");
  }
  if (!root.IsMap()) throw ConfigError(source + ": the file must be a map of fields, e.g. 'duration_s: 5'");
  ApplyOverrides(root, overrides);
  root = WithProfile(root, source);
  root = WithPlantProfile(root, source);
  Scenario s = LoadParams<Scenario>(root, source);
  s.source = source;
  backends::Registry::CheckName(s.locomotion.backend, source, "locomotion.backend");
  plants::Registry::CheckName(s.plant.engine, source, "plant.engine");
  const backends::Capabilities backend = BackendCapabilities(s);
  // timed events in order: load events strictly (each replaces the one before), the
  // others may coincide
  const auto in_order = [&](const auto& events, const std::string& field, bool strictly) {
    for (std::size_t i = 1; i < events.size(); ++i) {
      const double t = events[i].t_s, before = events[i - 1].t_s;
      if (strictly ? t <= before : t < before) {
        throw ConfigError(source + ": field '" + field + "[" + std::to_string(i) + "].t_s' " +
                          (strictly ? "must be later than the event before it"
                                    : "must not be earlier than the one before it"));
      }
    }
  };
  in_order(s.load_events, "load_events", true);
  in_order(s.push_events, "push_events", false);
  in_order(s.plant.motor_faults, "plant.motor_faults", false);
  model::CheckPatches(s.terrain, source);
  if (s.plant.SensorFaults() && s.estimator.type == EstimatorType::kGroundTruth && !backend.own_estimator) {
    throw ConfigError(source + ": the plant's sensor faults (bias, mounting, encoders, sensor delay) reach the "
                      "controller only through an estimator, and field 'estimator.type' is ground_truth; "
                      "set estimator.type: kalman");
  }
  if (s.controller_knows_load && !s.load_events.empty()) {
    throw ConfigError(source + ": field 'load_events': the oracle (controller_knows_load) knows "
                      "one load; it cannot follow load events");
  }
  const double stride_s = s.locomotion.gait_period_s;
  if (s.duration_s - s.log.metrics_start_s < stride_s) {
    throw ConfigError(source + ": field 'log.metrics_start_s' is " + FormatNumber(s.log.metrics_start_s) +
                      ", which leaves " + FormatNumber(s.duration_s - s.log.metrics_start_s) +
                      " s of the run (duration_s " + FormatNumber(s.duration_s) +
                      ") to measure, shorter than one gait cycle (" + FormatNumber(stride_s) +
                      " s); allowed range " + FormatRange({0.0, s.duration_s - stride_s}));
  }
  if (s.robot.empty()) s.robot = model::DefaultRobotPath();
  ResolveBeside(dir, &s.robot);
  compensators::Registry::ResolvePaths(s.compensators, dir);
  if (const std::string problem = FileProblem(s.robot); !problem.empty()) {
    throw ConfigError(source + ": field 'robot': '" + s.robot + "' " + problem);
  }
  CheckEntries(source, dir, &s);
  if (s.scale_to_robot) {
    const model::RobotParams robot = model::LoadRobotParams(s.robot);
    if (!robot.scale_from.empty()) {
      const model::LoadedRobot reference = model::LoadRobot(robot.scale_from, s.terrain);
      auto target = std::make_shared<Scenario::Compiled>(
          Scenario::Compiled{s.robot, TerrainYaml(s.terrain), model::LoadRobot(s.robot, s.terrain)});
      ScaleScenario(SimilarityBetween(reference.robot, target->loaded.robot), &s);
      s.scale_to_robot = false;
      s.compiled_robot = std::move(target);
    }
  }
  return s;
}

}  // namespace

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  const YAML::Node root = LoadYamlFile(path);
  const auto dir = std::filesystem::absolute(path).parent_path();
  return FromYaml(root, path, overrides, dir);
}

Scenario ParseScenario(const std::string& text, const std::string& source,
                       const std::vector<std::string>& overrides) {
  return FromYaml(ParseYaml(text, source), source, overrides, std::filesystem::current_path());
}

Scenario DefaultScenario(const std::vector<std::string>& overrides) {
  return FromYaml(YAML::Node(YAML::NodeType::Map), "--set", overrides,
                  std::filesystem::current_path());
}

namespace {

void SaveYaml(const YAML::Node& node, const std::string& path, const std::string& comment) {
  YAML::Emitter out;
  out << node;
  WriteFileAtomically(path, "# " + comment + "\n" + out.c_str() + "\n");
}

}  // namespace

model::LoadedRobot CompiledRobot(const Scenario& s) {
  const Scenario::Compiled* c = s.compiled_robot.get();
  if (c && c->robot == s.robot && c->terrain == TerrainYaml(s.terrain)) {
    return {model::CopyModel(c->loaded.model.get()), c->loaded.robot};
  }
  return model::LoadRobot(s.robot, s.terrain);
}

backends::Capabilities BackendCapabilities(const Scenario& s) {
  if (s.controller != ControllerType::kLocomotion) return {};
  return backends::Registry::CapabilitiesOf(s.locomotion.backend);
}

plants::Capabilities PlantCapabilities(const Scenario& s) { return plants::Registry::CapabilitiesOf(s.plant.engine); }

void SaveScenario(const Scenario& s, const std::string& path) {
  SaveYaml(SaveParams(s), path, "fully resolved scenario, as run");
}

void SaveRobot(const model::RobotParams& r, const std::string& path) {
  SaveYaml(SaveParams(r), path, "the robot description's parameters, as run");
}

}  // namespace mmc::experiment
