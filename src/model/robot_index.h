// Names to indices in a robot's compiled model, by the robot YAML's name map
// (model/robot_params.h): the one place that looks names up.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "common/types.h"
#include "model/mjcf_document.h"
#include "model/robot_params.h"

namespace mmc::model {

struct RobotIndex {
  int body_id = -1;                                 // torso
  int root_qpos = -1;                               // free joint: 3 position + 4 quaternion
  int root_dof = -1;                                // free joint: 3 linear + 3 angular
  std::array<int, kNumJoints> joint_id{};
  std::array<int, kNumJoints> qpos_adr{};
  std::array<int, kNumJoints> dof_adr{};
  std::array<int, kNumJoints> actuator_id{};
  std::array<std::array<int, kJointsPerLeg>, kNumLegs> link_body{};  // the joints' bodies
  std::array<int, kNumLegs> foot_site{};
  std::array<int, kNumLegs> foot_geom{};
  std::array<int, kNumLegs> touch_adr{};            // sensordata address of the foot touch
  int gyro_adr = -1, accel_adr = -1, quat_adr = -1;

  // The same index with its legs in another order: leg i of the result is leg order[i].
  RobotIndex Reordered(const std::array<int, kNumLegs>& order) const;
};

// What the controller needs and the MJCF lacks: sites at the feet and the IMU, and the
// sensors on them. The loader adds them to the XML and compiles again.
struct Additions {
  struct Site {
    std::string name;
    std::string geom;        // beside this geom, in its body; or
    std::string body;        // in this body
    double pos[3] = {0, 0, 0};
    double size = 0.01;
  };
  struct Sensor {
    std::string type, name, site;
  };
  std::vector<Site> sites;
  std::vector<Sensor> sensors;
  bool empty() const { return sites.empty() && sensors.empty(); }
};

// The names a pattern or list stands for, one per leg (per_leg) or per leg and joint;
// empty with a problem added if the list has the wrong length or the pattern no "{leg}".
std::vector<std::string> ExpandNames(const std::vector<std::string>& pattern_or_list, const RobotParams& p,
                                     bool per_leg, const std::string& field, const std::string& source,
                                     Problems* problems);

// Resolves every name of `p` in `m` (legs in the YAML's order) and checks the actuators;
// each problem goes to `problems` with its place in `doc`, and what the model lacks
// goes to `add` (null: nothing may be missing).
RobotIndex ResolveRobot(const mjModel* m, const RobotParams& p, const MjcfDocument& doc,
                        const std::string& source, Problems* problems, Additions* add);

// The joint torque per unit of actuator control (gear x gain) and the torque limit in
// N m (from ctrlrange and forcerange), of the actuator driving joint k.
double ActuatorTorquePerControl(const mjModel* m, int actuator);
double ActuatorTorqueLimit(const mjModel* m, int actuator);

}  // namespace mmc::model
