// MuJoCo as the plant's engine: its own copy of the robot's model with the load applied,
// the robot's motor model (sim/actuator.h) between command and joint, and the MJCF's
// sensors. The nominal model it is made from is left untouched, for the controller.
#pragma once

#include <Eigen/Core>

#include <cstdint>

#include "model/load.h"
#include "model/mujoco_ptr.h"
#include "model/robot_description.h"
#include "sim/actuator.h"
#include "sim/engine.h"
#include "sim/plant.h"

namespace mmc::sim {

class MujocoEngine final : public Engine {
 public:
  // `robot` describes `nominal` and must outlive the engine. A foot is in contact when its
  // touch sensor reads more than contact_threshold_n, N.
  MujocoEngine(const mjModel* nominal, const model::RobotDescription& robot, const model::LoadParams& load,
               const ActuatorParams& actuator, double physics_dt_s, double contact_threshold_n);

  void Reset(const Vec3& p_WB, const Quat& q_WB, const Vec12& q) override;
  // The masses go back to the nominal model's and the new load is applied.
  void SetLoad(const model::LoadParams& load) override;
  // The motor model, then mj_step2 and step1: afterwards the kinematics match the new state.
  void Step(const Vec12& tau_cmd, const Vec12& torque_fraction) override;
  void SetPush(const Vec3& f_W) override;
  void ReadState(RobotState* state) const override;
  RawSensors Raw() const override;
  const Vec12& applied_torque() const override { return tau_applied_; }
  // sum r_i x f_i over all contacts
  const Vec3& ground_force_W() const override { return ground_force_W_; }
  const Vec3& ground_moment_W() const override { return ground_moment_W_; }
  const mjModel* model() const override { return model_.get(); }
  const mjData* data() const override { return data_.get(); }
  mjData* data_for_rendering() override { return data_.get(); }

  // MuJoCo's state as mj_step2 needs it (time, qpos as step1 last received it,
  // qvel, act, ctrl, applied forces, the constraint solver's warm start) and the sensors,
  // whose acceleration-stage values (touch, accelerometer) step1 does not recompute.
  // Restore, after the plant has set the load again, reruns step1, which then normalises the same
  // quaternion the same way (normalising twice can move its last bit).
  void SaveState(StateWriter& w) const override;
  void RestoreState(StateReader& r) override;

 private:
  void SumGroundWrench();
  // step1 on the current state, keeping qpos as step1 received it for a checkpoint
  void Step1();

  const model::RobotDescription* robot_;
  const model::RobotIndex& index_;
  model::ModelPtr model_;
  model::ModelPtr unloaded_;  // the nominal masses, to start each load from
  model::DataPtr data_;
  model::DataPtr load_data_;       // mj_setConst's workspace for load changes
  Eigen::VectorXd qpos_step1_in_;  // qpos before step1 normalised its quaternions, nq
  ActuatorModel actuator_;
  double physics_dt_s_;
  double contact_threshold_n_;
  Vec12 tau_applied_ = Vec12::Zero();
  Vec3 ground_force_W_ = Vec3::Zero(), ground_moment_W_ = Vec3::Zero();
};

// A plant on MuJoCo, for what steps a plant without a scenario (tests, benchmarks).
Plant MakeMujocoPlant(const mjModel* nominal, const model::RobotDescription& robot, const model::LoadParams& load,
                      const ActuatorParams& actuator, const PlantParams& params, std::uint64_t seed = 1);

}  // namespace mmc::sim
