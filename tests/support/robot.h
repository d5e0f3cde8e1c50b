// The shipped Mini Cheetah, loaded once per test binary: its nominal model and description.
#pragma once

#include "model/robot_description.h"
#include "model/scene.h"

namespace mmc::support {

struct LoadedRobot {
  model::RobotParams params;
  model::ModelPtr model;
  model::RobotDescription robot;

  explicit LoadedRobot(const std::string& yaml, const model::TerrainParams& terrain = {})
      : params(model::LoadRobotParams(yaml)),
        model(model::LoadScene(params.mjcf, terrain)),
        robot(model::RobotDescription::Build(model.get(), params, yaml)) {}
};

inline const LoadedRobot& MiniCheetah() {
  static const LoadedRobot r(model::DefaultRobotPath());
  return r;
}

}  // namespace mmc::support
