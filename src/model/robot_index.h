// Names to indices in a robot's MJCF, by the naming convention of RobotParams
// (model/robot_description.h): the one place that looks names up.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "common/types.h"

namespace mmc::model {

struct RobotIndex {
  int body_id = -1;                                 // torso
  int root_qpos = -1;                               // free joint: 3 position + 4 quaternion
  int root_dof = -1;                                // free joint: 3 linear + 3 angular
  std::array<int, kNumJoints> joint_id{};
  std::array<int, kNumJoints> qpos_adr{};
  std::array<int, kNumJoints> dof_adr{};
  std::array<int, kNumJoints> actuator_id{};
  std::array<std::array<int, kJointsPerLeg>, kNumLegs> link_body{};  // abad, hip, knee bodies
  std::array<int, kNumLegs> foot_site{};
  std::array<int, kNumLegs> foot_geom{};
  std::array<int, kNumLegs> touch_adr{};            // sensordata address of the foot touch
  int gyro_adr = -1, accel_adr = -1, quat_adr = -1;

  // Resolves every name (legs: kNumLegs names, joints: kJointsPerLeg); throws
  // std::runtime_error naming the first one missing.
  static RobotIndex Build(const mjModel* m, const std::string& torso_body,
                          const std::string& root_joint, const std::vector<std::string>& legs,
                          const std::vector<std::string>& joints);
};

}  // namespace mmc::model
