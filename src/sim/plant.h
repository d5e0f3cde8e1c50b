// The simulated robot: MuJoCo with the load applied and the motor model in the loop.
// The plant owns its own copy of the model; the nominal model it was made from is
// left untouched, for the controller.
#pragma once

#include <cstdint>

#include <random>
#include <vector>

#include "common/robot_state.h"
#include "common/sensors.h"
#include "common/state_io.h"
#include "model/load.h"
#include "model/mujoco_ptr.h"
#include "model/robot_index.h"
#include "sim/actuator.h"

namespace mmc::sim {

struct PlantParams {
  double physics_dt_s = 0.0005;      // MuJoCo step, s
  double contact_threshold_n = 1.0;  // foot touch force above which the foot is in contact
  // white noise on the IMU readings (standard deviations); the seed is the scenario's
  double gyro_noise_rad_s = 0.0;
  double accel_noise_mps2 = 0.0;
  double orientation_noise_rad = 0.0;

  template <class V>
  void Visit(V& v) {
    v("physics_dt_s", physics_dt_s, Range{1e-5, 0.005});
    v("contact_threshold_n", contact_threshold_n, Range{0.0, 100.0});
    v("gyro_noise_rad_s", gyro_noise_rad_s, Range{0.0, 1.0});
    v("accel_noise_mps2", accel_noise_mps2, Range{0.0, 10.0});
    v("orientation_noise_rad", orientation_noise_rad, Range{0.0, 0.2});
  }
};

// Where the joint angles and the height of InitialPose default from: the robot's stand
// pose at its trotting height, or its folded posture lying on the ground.
enum class Posture { kStand, kFolded };
inline constexpr Names<Posture, 2> kPostureNames = {{{Posture::kStand, "stand"}, {Posture::kFolded, "folded"}}};

// The starting configuration: torso position and roll/pitch/yaw, joint angles.
struct InitialPose {
  Posture posture = Posture::kStand;
  std::array<double, 3> p_WB_m = {0.0, 0.0, 0.0};  // a height of 0: the posture's
  std::array<double, 3> rpy_rad = {0.0, 0.0, 0.0};
  // 3 angles for every leg (joint order), 12 (legs in the controller's order), or none:
  // the posture's
  std::vector<double> leg_q_rad = {};

  template <class V>
  void Visit(V& v) {
    v("posture", posture, kPostureNames);
    v("p_WB_m", p_WB_m, Range{-100.0, 100.0});
    v("rpy_rad", rpy_rad, Range{-3.2, 3.2});
    v("leg_q_rad", leg_q_rad, Range{-3.2, 3.2});
  }
};

class Plant {
 public:
  // `robot` describes `nominal` and must outlive the plant.
  Plant(const mjModel* nominal, const model::RobotDescription& robot, const model::LoadParams& load,
        const ActuatorParams& actuator, const PlantParams& params, std::uint64_t seed = 1);

  // Throws ConfigError unless leg_q_rad has 0, 3 or 12 angles.
  void Reset(const InitialPose& pose);

  // Changes the load at run time (the viewer's key): the plant's masses go back to the
  // nominal model's and the new load is applied; the state is kept.
  void SetLoad(const model::LoadParams& load);
  const model::LoadParams& load() const { return load_; }

  // Joint torques to request from the motors until the next command, N m.
  void SetTorqueCommand(const Vec12& tau_cmd) { tau_cmd_ = tau_cmd; }

  // One physics step: the motor model turns the command into torques, then MuJoCo
  // integrates. Afterwards the kinematics match the new state.
  void Step();

  // The true state, in the conventions of RobotState.
  void ReadState(RobotState* state) const;

  // The sensors: MuJoCo's IMU sensors with the configured noise, encoders, touch.
  void ReadSensors(SensorData* sensors);

  // Exact simulated time: steps x dt, not MuJoCo's accumulated sum.
  double time() const { return static_cast<double>(steps_) * params_.physics_dt_s; }
  const Vec12& applied_torque() const { return tau_applied_; }
  // The ground's force on the robot over the last step, N, in W, and its moment about
  // the robot's whole-body centre of mass, N m, in W: the truth that a single-rigid-body
  // plan is checked against (sum r_i x f_i of all contacts).
  const Vec3& ground_force_W() const { return ground_force_W_; }
  const Vec3& ground_moment_W() const { return ground_moment_W_; }
  const model::RobotIndex& index() const { return index_; }
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  // For MuJoCo's visualiser, which writes scratch fields; never for stepping.
  mjData* data_for_rendering() { return data_.get(); }
  const PlantParams& params() const { return params_; }

  // Its state for a checkpoint: the load; MuJoCo's state as mj_step2 needs it (time,
  // qpos as step1 last received it, qvel, act, ctrl, applied forces, the constraint
  // solver's warm start) and the sensors, whose acceleration-stage values (touch,
  // accelerometer) step1 does not recompute; the motor and noise state. Restore
  // re-applies the load and reruns step1, which then normalises the same quaternion
  // the same way (normalising twice can move its last bit).
  void SaveState(StateWriter& w) const;
  void RestoreState(StateReader& r);

 private:
  void SumGroundWrench();
  // step1 on the current state, keeping qpos as step1 received it for a checkpoint
  void Step1();

  const model::RobotDescription* robot_;
  model::ModelPtr model_;
  model::ModelPtr unloaded_;  // the nominal masses, to start each load from
  model::LoadParams load_;
  model::DataPtr data_;
  model::DataPtr load_data_;  // mj_setConst's workspace for load changes
  Eigen::VectorXd qpos_step1_in_;  // qpos before step1 normalised its quaternions, nq
  model::RobotIndex index_;
  ActuatorModel actuator_;
  PlantParams params_;
  std::int64_t steps_ = 0;
  Vec12 tau_cmd_ = Vec12::Zero();
  Vec12 tau_applied_ = Vec12::Zero();
  Vec3 ground_force_W_ = Vec3::Zero(), ground_moment_W_ = Vec3::Zero();
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace mmc::sim
