#include "mit/conventions.h"

#include <filesystem>

#include "model/robot_params.h"

namespace mmc::mit {

Vec12 JointSigns(const model::RobotDescription& robot) {
  Vec12 s;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Vec3 p_BF;
    Mat3 J;
    robot.legs[leg].FootPositionAndJacobian(Vec3::Zero(), &p_BF, &J);
    s[3 * leg] = J(1, 0) >= 0.0 ? 1.0 : -1.0;
    s[3 * leg + 1] = J(0, 1) >= 0.0 ? 1.0 : -1.0;
    s[3 * leg + 2] = J(0, 2) >= 0.0 ? 1.0 : -1.0;
  }
  return s;
}

bool IsMitsRobot(const std::string& robot_path) {
  return std::filesystem::weakly_canonical(robot_path) == std::filesystem::weakly_canonical(model::DefaultRobotPath());
}

}  // namespace mmc::mit
