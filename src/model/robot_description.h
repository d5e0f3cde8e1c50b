// What the controller knows of the robot: read from its MJCF (names and order, the leg
// chains, the nominal mass, centre of mass and inertia) and from a small robot YAML for
// what the MJCF cannot say (the leg order and names, the stand pose, the trotting height,
// the MPC's lumped body model). Nothing here is specific to the Mini Cheetah: a robot is
// any MJCF with a floating torso and four legs of three hinge joints each.
//
// Frames: B is the torso body frame (x forward, y left, z up) at the torso origin.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/types.h"
#include "model/mujoco_ptr.h"
#include "model/robot_index.h"
#include "model/scene.h"

namespace mmc::model {

// The robot YAML. MJCF names follow one convention: joint and actuator
// <leg>_<joint>, link bodies <leg>_<joint>, foot site and geom <leg>_foot, foot touch
// sensor <leg>_touch, IMU sensors imu_gyro, imu_accel and imu_quat.
struct RobotParams {
  std::string name = "robot";
  std::string mjcf;                    // the robot's MJCF, relative to the YAML file
  std::string torso_body = "body";
  std::string root_joint = "root";     // the torso's free joint
  // The controller's leg order: right front, left front, right hind, left hind (the
  // gaits' phase offsets are given in this order; the geometry must agree).
  std::vector<std::string> leg_names = {"FR", "FL", "HR", "HL"};
  std::vector<std::string> joint_names = {"abad", "hip", "knee"};  // torso outwards
  std::array<double, 3> stand_q_rad = {0.0, 0.0, 0.0};  // every leg, in joint order
  double body_height_m = 0.3;          // trotting height of the torso origin over the ground
  // The MPC's single rigid body. Zero: the whole robot's mass, and the diagonal of its
  // inertia about its centre of mass at the stand pose, both from the MJCF.
  double mpc_mass_kg = 0.0;
  std::array<double, 3> mpc_inertia_kg_m2 = {0.0, 0.0, 0.0};  // diagonal, in B
  // The controller's safety stage on the compensators' summed force per leg. Zero: from
  // the robot's weight W = m g, the norm W and the rate W per millisecond.
  double compensation_max_force_n = 0.0;
  double compensation_max_force_rate_n_per_s = 0.0;

  template <class V>
  void Visit(V& v) {
    v("name", name);
    v("mjcf", mjcf);
    v("torso_body", torso_body);
    v("root_joint", root_joint);
    v("leg_names", leg_names);
    v("joint_names", joint_names);
    v("stand_q_rad", stand_q_rad, Range{-3.2, 3.2});
    v("body_height_m", body_height_m, Range{0.02, 2.0});
    v("mpc_mass_kg", mpc_mass_kg, Range{0.0, 1000.0});
    v("mpc_inertia_kg_m2", mpc_inertia_kg_m2, Range{0.0, 1000.0});
    v("compensation_max_force_n", compensation_max_force_n, Range{0.0, 1e5});
    v("compensation_max_force_rate_n_per_s", compensation_max_force_rate_n_per_s, Range{0.0, 1e8});
  }
};

// Loads a robot YAML strictly and resolves `mjcf` to an absolute path.
RobotParams LoadRobotParams(const std::string& path);

// The shipped Mini Cheetah's robot YAML.
std::string DefaultRobotPath();

// One leg as a serial chain of three hinge joints, taken from the MJCF's bodies between
// the torso and the foot site. For joint angles q (rad, torso outwards):
//   T_B,k(q) = T_B,k-1 Trans(pos_k) Rot(quat_k) Trans(j_k) Rot(a_k, q_k) Trans(-j_k)
//   p_BF = T_B,3 p_foot,
//   J = d p_BF / d q,  column k = a_B,k x (p_BF - j_B,k)      (3 x 3, m/rad)
// with pos_k, quat_k a body's pose in its parent, j_k and a_k its joint's anchor and axis,
// and bodies without joints composed in. The foot's velocity relative to the body is
// J qd, and a force f at the foot (in B) maps to the joint torques J^T f.
class LegChain {
 public:
  LegChain() = default;
  // Throws std::runtime_error unless the path from `foot_site` to `torso_body` holds
  // exactly the three hinge joints `joints`, in that order from the torso.
  LegChain(const mjModel* m, int torso_body, int foot_site, const std::array<int, 3>& joints);

  // Foot position in B, m.
  Vec3 FootPosition(const Vec3& q) const;
  // Foot position in B and the Jacobian d p_BF / d q.
  void FootPositionAndJacobian(const Vec3& q, Vec3* p_BF, Mat3* J) const;
  // The first joint's anchor in B (the "hip" of the footstep rule), m.
  const Vec3& root_B() const { return root_B_; }

 private:
  struct Link {
    Mat3 R_parent = Mat3::Identity();  // the link's frame in its parent link's (or B)
    Vec3 p_parent = Vec3::Zero();      // its origin there, m
    Vec3 anchor = Vec3::Zero();        // the joint anchor in the link frame, m
    Vec3 axis = Vec3::UnitX();         // the joint axis in the link frame, unit
  };
  std::array<Link, 3> links_{};
  Vec3 p_foot_ = Vec3::Zero();         // the foot site in the last link frame, m
  Vec3 root_B_ = Vec3::Zero();
};

// The robot as the controller and the plant see it. Built once from the NOMINAL model.
struct RobotDescription {
  RobotParams params;
  RobotIndex index;
  std::array<LegChain, kNumLegs> legs;
  std::array<double, kNumLegs> side{};    // +1 left, -1 right (sign of the hip's y in B)
  std::array<double, kNumLegs> front{};   // +1 front, -1 hind (sign of the hip's x in B)
  double foot_radius_m = 0.0;             // the ground lies this far below a foot site
  double mass_kg = 0.0;                   // whole robot, from the MJCF
  Vec3 com_stand_B = Vec3::Zero();        // whole-robot COM at the stand pose, in B, m
  Mat3 inertia_stand_B = Mat3::Zero();    // about that COM, in B, kg m^2
  double mpc_mass_kg = 0.0;               // the MPC's body model: params or the MJCF's
  Vec3 mpc_inertia_B = Vec3::Zero();
  double compensation_max_force_n = 0.0;  // the safety stage's limits: params or the weight's
  double compensation_max_force_rate_n_per_s = 0.0;

  // Resolves every name and builds the chains; a model without the named bodies, joints,
  // sites or sensors, or whose legs are not in the stated order, is a ConfigError that
  // names the robot YAML (`source`) and what is missing.
  static RobotDescription Build(const mjModel* m, const RobotParams& params,
                                const std::string& source);

  Vec3 StandPose() const { return {params.stand_q_rad[0], params.stand_q_rad[1], params.stand_q_rad[2]}; }
};

// A robot loaded from its YAML: its nominal model compiled in a terrain's scene, and the
// description of that model. Any problem is a ConfigError naming the file.
struct LoadedRobot {
  ModelPtr model;
  RobotDescription robot;
};
LoadedRobot LoadRobot(const std::string& robot_yaml, const TerrainParams& terrain);

// The whole robot's centre of mass in B and its inertia about it (in B), for every leg
// at leg_q, computed by MuJoCo on model m.
void WholeBodyInertia(const mjModel* m, const RobotIndex& index, const Vec3& leg_q, Vec3* com_B,
                      Mat3* inertia_B);

}  // namespace mmc::model
