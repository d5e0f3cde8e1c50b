#include "experiment/scenario.h"

#include <filesystem>
#include <fstream>

#include "model/robot_description.h"

namespace mmc::experiment {
namespace {

// A relative path names a file beside the scenario file.
void ResolveBeside(const std::filesystem::path& dir, std::string* path) {
  if (!path->empty() && std::filesystem::path(*path).is_relative()) {
    *path = (dir / *path).lexically_normal().string();
  }
}

Scenario FromYaml(YAML::Node root, const std::string& source,
                  const std::vector<std::string>& overrides, const std::filesystem::path& dir) {
  ApplyOverrides(root, overrides);
  Scenario s = LoadParams<Scenario>(root, source);
  if (s.robot.empty()) s.robot = model::DefaultRobotPath();
  ResolveBeside(dir, &s.robot);
  ResolveBeside(dir, &s.compensators.motor_map.load_file);
  if (!std::filesystem::is_regular_file(s.robot)) {
    throw ConfigError(source + ": field 'robot': file '" + s.robot + "' not found");
  }
  return s;
}

}  // namespace

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  const YAML::Node root = LoadYamlFile(path);
  const auto dir = std::filesystem::absolute(path).parent_path();
  return FromYaml(root, path, overrides, dir);
}

Scenario DefaultScenario(const std::vector<std::string>& overrides) {
  return FromYaml(YAML::Node(YAML::NodeType::Map), "--set", overrides,
                  std::filesystem::current_path());
}

namespace {

void SaveYaml(const YAML::Node& node, const std::string& path, const std::string& comment) {
  YAML::Emitter out;
  out << node;
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f << "# " << comment << "\n" << out.c_str() << "\n";
}

}  // namespace

void SaveScenario(const Scenario& s, const std::string& path) {
  SaveYaml(SaveParams(s), path, "fully resolved scenario, as run");
}

void SaveRobot(const model::RobotParams& r, const std::string& path) {
  SaveYaml(SaveParams(r), path, "the robot description's parameters, as run");
}

}  // namespace mmc::experiment
