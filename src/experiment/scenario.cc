#include "experiment/scenario.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "common/atomic_file.h"
#include "common/resources.h"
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

// A relative path names a file beside the scenario file.
void ResolveBeside(const std::filesystem::path& dir, std::string* path) {
  if (!path->empty() && std::filesystem::path(*path).is_relative()) {
    *path = (dir / *path).lexically_normal().string();
  }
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

// A named profile (experiments/profiles/NAME.yaml) under the scenario's own fields.
YAML::Node WithProfile(const YAML::Node& root, const std::string& source) {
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
  const YAML::Node overlay = LoadYamlFile(path);
  if (overlay.IsMap() && overlay["profile"]) throw ConfigError(path + ": a profile cannot name a profile");
  return Merged(overlay, root);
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
  Scenario s = LoadParams<Scenario>(root, source);
  s.source = source;
  for (std::size_t i = 1; i < s.load_events.size(); ++i) {
    if (s.load_events[i].t_s <= s.load_events[i - 1].t_s) {
      throw ConfigError(source + ": field 'load_events[" + std::to_string(i) +
                        "].t_s' must be later than the event before it");
    }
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

void SaveScenario(const Scenario& s, const std::string& path) {
  SaveYaml(SaveParams(s), path, "fully resolved scenario, as run");
}

void SaveRobot(const model::RobotParams& r, const std::string& path) {
  SaveYaml(SaveParams(r), path, "the robot description's parameters, as run");
}

}  // namespace mmc::experiment
