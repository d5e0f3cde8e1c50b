// The robot YAML: what a robot's MJCF cannot say, and how to read the MJCF as it was
// published. Names are mapped by pattern or by list, so the MJCF needs no editing:
//   a pattern is one entry with "{leg}" (and "{joint}"), expanded for each leg name of
//   `leg_names` (and joint name of `joint_names`), e.g. "{leg}_{joint}_joint";
//   a list gives every name, legs in the order of `leg_names` (joints inner).
// Empty lists mean "find it in the model, or add it": actuators by their transmission,
// the feet as the distal contact geoms of the legs, foot sites at the feet's contact
// points, touch sensors over the feet, the IMU on the torso and its sensors; whatever is
// added is added to the XML in memory, before compiling again.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "common/config.h"
#include "model/mjcf_document.h"

namespace mmc::model {

// What to do with a servo (a <position> actuator, or a <general> one with a position
// bias): the controller commands joint torques, so a servo runs as a torque motor (its
// gain 1, its bias gone) limited by its force range, or is refused.
enum class PositionActuators { kRefuse, kAsMotors };
inline constexpr Names<PositionActuators, 2> kPositionActuatorsNames = {
    {{PositionActuators::kRefuse, "refuse"}, {PositionActuators::kAsMotors, "as_motors"}}};

// The motor model the plant applies to every commanded torque (sim/actuator.h): ideal
// torque sources capped at the MJCF's limits, or brushless motors with gears, whose
// back-EMF takes torque away with speed.
enum class MotorModelType { kIdeal, kBldc };
inline constexpr Names<MotorModelType, 2> kMotorModelTypeNames = {
    {{MotorModelType::kIdeal, "ideal"}, {MotorModelType::kBldc, "bldc"}}};

struct MotorParams {
  MotorModelType model = MotorModelType::kIdeal;
  std::array<double, 3> gear_ratio = {1.0, 1.0, 1.0};  // per joint of a leg (bldc)
  double kt = 0.05;                  // N m / A, per phase (bldc)
  double resistance_ohm = 0.173;     // (bldc)
  double battery_v = 24.0;           // (bldc)

  template <class V>
  void Visit(V& v) {
    v("model", model, kMotorModelTypeNames);
    v("gear_ratio", gear_ratio, Range{0.1, 100.0}, RobotFact(kUnitless));
    v("kt", kt, Range{1e-4, 1.0}, RobotFact(Unit{0, 0, 0, 0, "N m/A"}));
    v("resistance_ohm", resistance_ohm, Range{1e-4, 10.0}, RobotFact(Unit{0, 0, 0, 0, "ohm"}));
    v("battery_v", battery_v, Range{1.0, 1000.0}, RobotFact(Unit{0, 0, 0, 0, "V"}));
  }
};

struct RobotParams {
  std::string name = "robot";
  // The robot's MJCF, relative to the YAML file; "${VAR}" is the environment variable VAR.
  std::string mjcf;
  std::string torso_body;              // empty: the body of the model's free joint
  std::string root_joint;              // empty: the model's free joint, found by its type
  // The legs, any order: the controller orders them right front, left front, right hind,
  // left hind by the positions of their hips.
  std::vector<std::string> leg_names = {"FR", "FL", "HR", "HL"};
  std::vector<std::string> joint_names = {"abad", "hip", "knee"};  // torso outwards
  std::vector<std::string> joints = {"{leg}_{joint}"};  // the hinge joints: pattern or 12 names
  std::vector<std::string> actuators;  // pattern or 12 names; empty: each joint's actuator
  // The feet: pattern or 4 names; empty: each leg's contact geom farthest from its last
  // joint (on that joint's body or below it). A sphere's centre is its contact
  // point; other shapes get one from their geometry (FootContact in model/robot_index.h).
  std::vector<std::string> foot_geoms;
  std::vector<std::string> foot_sites;     // empty: added at the feet's contact points
  std::vector<std::string> touch_sensors;  // empty: added over the feet
  // The IMU's site, on the torso; empty: the torso's site that a gyro reads, else its site
  // named "imu", else one added at the torso's origin. A site rotated in the torso gets a
  // site beside it with the torso's axes, which the controller reads.
  std::string imu_site;
  PositionActuators position_actuators = PositionActuators::kRefuse;
  // Each joint's torque limit, N m at the joint: 3 values (every leg) or 12 (legs in the
  // order of leg_names), or none: from the model (an actuator's ctrlrange x gain for a
  // motor, its forcerange, a joint's actuatorfrcrange, the smallest that applies).
  std::vector<double> torque_limit_nm;
  MotorParams motor;
  // The stand pose: 3 angles for every leg, 12 (legs in controller order), or none: the
  // leg joints of the model's keyframe `stand_keyframe` if it has one and no body_height_m
  // is given, else the feet under the hips at the trotting height, knees bent the way the
  // joint limits allow.
  std::vector<double> stand_q_rad;
  std::string stand_keyframe = "home";  // empty: no keyframe
  // Trotting height of the torso origin over the ground; 0: the legs extended to
  // stand_leg_extension of their reach (hip to foot with the knee straight).
  double body_height_m = 0.0;
  double stand_leg_extension = 0.65;
  // `info` refuses a stand pose that needs more than this share of a joint's torque limit
  // to hold the robot still with the scenario's load: trotting, two feet hold what four did.
  double stand_torque_share_max = 0.5;
  // Lying folded on the ground, where a stand-up starts (initial.posture: folded): 3 or
  // 12 angles and the torso's height; none: the robot has no folded posture.
  std::vector<double> folded_q_rad;
  double folded_height_m = 0.0;
  // The MPC's single rigid body. Zero: the whole robot's mass, and the diagonal of its
  // inertia about its centre of mass at the stand pose, both from the MJCF.
  double mpc_mass_kg = 0.0;
  std::array<double, 3> mpc_inertia_kg_m2 = {0.0, 0.0, 0.0};  // diagonal, in B
  // The controller's safety stage on the compensators' summed force per leg. Zero: from
  // the robot's weight W = m g, the norm W and the rate W per millisecond.
  double compensation_max_force_n = 0.0;
  double compensation_max_force_rate_n_per_s = 0.0;
  // The robot the scenarios' gains were tuned on (a robot YAML, relative to this one):
  // the scenario is scaled from it to this robot by dynamic similarity
  // (experiment/robot_scaling.h). Empty: the scenario's numbers are this robot's.
  std::string scale_from;

  template <class V>
  void Visit(V& v) {
    v("name", name);
    v("mjcf", mjcf);
    v("torso_body", torso_body);
    v("root_joint", root_joint);
    v("leg_names", leg_names);
    v("joint_names", joint_names);
    v("joints", joints);
    v("actuators", actuators);
    v("foot_geoms", foot_geoms);
    v("foot_sites", foot_sites);
    v("touch_sensors", touch_sensors);
    v("imu_site", imu_site);
    v("position_actuators", position_actuators, kPositionActuatorsNames);
    v("torque_limit_nm", torque_limit_nm, Range{1e-3, 1e5}, RobotFact(kNewtonMeter));
    v.Section("motor", motor);
    v("stand_q_rad", stand_q_rad, Range{-3.2, 3.2}, RobotFact(kRadian));
    v("stand_keyframe", stand_keyframe);
    v("body_height_m", body_height_m, Range{0.0, 2.0}, RobotFact(kMeter));
    v("stand_leg_extension", stand_leg_extension, Range{0.2, 0.98}, RobotFact(kUnitless));
    v("stand_torque_share_max", stand_torque_share_max, Range{0.01, 1.0}, RobotFact(kUnitless));
    v("folded_q_rad", folded_q_rad, Range{-3.2, 3.2}, RobotFact(kRadian));
    v("folded_height_m", folded_height_m, Range{0.0, 2.0}, RobotFact(kMeter));
    v("mpc_mass_kg", mpc_mass_kg, Range{0.0, 1000.0}, RobotFact(kKilogram));
    v("mpc_inertia_kg_m2", mpc_inertia_kg_m2, Range{0.0, 1000.0}, RobotFact(kKilogramMeterSquared));
    v("compensation_max_force_n", compensation_max_force_n, Range{0.0, 1e5}, RobotFact(kNewton));
    v("compensation_max_force_rate_n_per_s", compensation_max_force_rate_n_per_s, Range{0.0, 1e8},
      RobotFact(kNewtonPerSecond));
    v("scale_from", scale_from);
  }
};

// Loads a robot YAML strictly and resolves `mjcf` and `scale_from` to absolute paths.
RobotParams LoadRobotParams(const std::string& path);

// The shipped Mini Cheetah's robot YAML.
std::string DefaultRobotPath();

}  // namespace mmc::model
