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
  std::array<double, kNumLegs> foot_radius{};       // the feet's contact radii (FootContact), m
  int gyro_adr = -1, accel_adr = -1, quat_adr = -1;

  // The same index with its legs in another order: leg i of the result is leg order[i].
  RobotIndex Reordered(const std::array<int, kNumLegs>& order) const;

  // Writes a pose into the model's qpos (nq numbers): the torso at p_WB (m, in W) turned
  // by q_WB, the joints at q (rad, legs in this index's order).
  void WritePose(const Vec3& p_WB, const Quat& q_WB, const Vec12& q, double* qpos) const;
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

// Resolves every name of `p` in `m` (legs in the YAML's order) and finds what the YAML
// leaves out (the feet, the IMU); each problem goes to `problems` with its place in `doc`,
// and what the model lacks goes to `add` (null: nothing may be missing).
RobotIndex ResolveRobot(const mjModel* m, const RobotParams& p, const MjcfDocument& doc,
                        const std::string& source, Problems* problems, Additions* add);

// Makes each leg joint's actuator in `m` a torque source, as the controller commands, and
// checks it. A servo (an affine bias, as <position> writes) is refused unless
// p.position_actuators is as_motors; then its gain becomes 1 and its bias goes. The torque
// limit at the joint is the smallest of: a motor's ctrlrange x gain x gear, the
// forcerange x gear, the joint's actuatorfrcrange (MuJoCo 3) and p.torque_limit_nm; where
// it is not the actuator's own, it is written into the actuator's forcerange. A joint with
// no limit from any of these is a problem naming the YAML field to set.
void MakeTorqueSources(mjModel* m, const RobotParams& p, const RobotIndex& index, const MjcfDocument& doc,
                       const std::string& source, Problems* problems);

// The joint torque per unit of actuator control (gear x gain) and the torque limit in
// N m (from ctrlrange and forcerange), of the actuator driving joint k.
double ActuatorTorquePerControl(const mjModel* m, int actuator);
double ActuatorTorqueLimit(const mjModel* m, int actuator);

// Where a foot touches the ground, in the frame of the foot geom's body: the centre of the
// sphere that stands for it, and its radius (m). A sphere is itself; a capsule is the
// sphere at its end farther from `joint` (the leg's last joint, on the geom's body or above
// it); a box, ellipsoid,
// cylinder or mesh is the sphere of radius its smallest half-extent inside its support
// point along the direction from the joint's anchor to the geom's centre (at qpos0). A
// touch sensor's site of radius touch_radius_m about p_body holds every contact point of
// the foot with the ground: 1.25 radius_m for a sphere or capsule, else 1.25 times the
// distance to the geom's farthest point.
struct FootContact {
  Vec3 p_body = Vec3::Zero();
  double radius_m = 0.0;
  double touch_radius_m = 0.0;
  const char* shape = "";  // the geom's type, as MJCF writes it
};
FootContact FindFootContact(const mjModel* m, int geom, int joint);

}  // namespace mmc::model
