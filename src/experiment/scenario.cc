#include "experiment/scenario.h"

#include <filesystem>
#include <fstream>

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
  if (s.model.empty()) s.model = model::DefaultRobotPath();
  ResolveBeside(dir, &s.model);
  ResolveBeside(dir, &s.motor_map.load_file);
  if (!std::filesystem::is_regular_file(s.model)) {
    throw ConfigError(source + ": field 'model': file '" + s.model + "' not found");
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

void SaveScenario(const Scenario& s, const std::string& path) {
  YAML::Emitter out;
  out << SaveParams(s);
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f << "# fully resolved scenario, as run\n" << out.c_str() << "\n";
}

}  // namespace mmc::experiment
