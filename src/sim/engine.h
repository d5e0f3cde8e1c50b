// A physics engine under the plant: the rigid-body dynamics, the ground and the robot's
// motors. The plant (sim/plant.h) puts what every engine shares around it: the pose to
// start from, the clock, the delay lines and the sensor and motor faults. An engine is
// made by its plant entry (plants/registry.h), from the scenario's `plant.engine`.
//
// Conventions: legs and joints in the controller's order (FR, FL, HR, HL; ab/ad, hip,
// knee), the torso's frame B and the world W as in RobotState, N, N m, m, s, rad.
#pragma once

#include <array>

#include <mujoco/mujoco.h>

#include "common/robot_state.h"
#include "common/state_io.h"
#include "common/types.h"
#include "model/load.h"

namespace mmc::sim {

// What the robot's sensors measure now, exactly, before bias, mounting, quantisation and
// noise: the IMU's orientation q_WB, its rate (rad/s) and specific force (m/s^2) in B,
// the encoders, the torques the motors applied and the feet's touch.
struct RawSensors {
  Quat q_WB = Quat::Identity();
  Vec3 gyro = Vec3::Zero(), accel = Vec3::Zero();
  Vec12 q = Vec12::Zero(), qd = Vec12::Zero(), tau = Vec12::Zero();
  std::array<bool, kNumLegs> contact{};

  template <class A>
  void State(A& ar) {
    ar(q_WB)(gyro)(accel)(q)(qd)(tau)(contact);
  }
};

class Engine {
 public:
  virtual ~Engine() = default;

  // At rest in this configuration: the torso at p_WB (m, in W) turned by q_WB, the joints
  // at q (rad); no push, no torque applied.
  virtual void Reset(const Vec3& p_WB, const Quat& q_WB, const Vec12& q) = 0;

  // The load from now on, over the nominal masses; the state is kept.
  virtual void SetLoad(const model::LoadParams& load) = 0;

  // One physics step with tau_cmd (N m) commanded: the engine's motor model turns it into
  // torques, joint k delivers torque_fraction[k] of those (a weak motor), and the
  // dynamics integrate. Afterwards the state, the kinematics and the sensors are the new
  // state's.
  virtual void Step(const Vec12& tau_cmd, const Vec12& torque_fraction) = 0;

  // A force on the torso at its centre of mass, N in W, until changed.
  virtual void SetPush(const Vec3& f_W) = 0;

  // The true state, in the conventions of RobotState; time_s is left to the caller.
  virtual void ReadState(RobotState* state) const = 0;
  virtual RawSensors Raw() const = 0;

  // The torques the motors applied in the last step, N m.
  virtual const Vec12& applied_torque() const = 0;
  // The ground's force on the robot over the last step, N in W, and its moment about the
  // whole-body centre of mass, N m in W.
  virtual const Vec3& ground_force_W() const = 0;
  virtual const Vec3& ground_moment_W() const = 0;

  // The MuJoCo model and data that show this plant (its own, for MuJoCo; the robot's
  // description posed in the engine's state, for another engine): for the viewer, the
  // renderer and reports of its masses; never for stepping. The visualiser writes
  // scratch fields of the data.
  virtual const mjModel* model() const = 0;
  virtual const mjData* data() const = 0;
  virtual mjData* data_for_rendering() = 0;

  // Its state for a checkpoint, load included; a restored engine continues bit for bit.
  virtual void SaveState(StateWriter& w) const = 0;
  virtual void RestoreState(StateReader& r) = 0;
};

}  // namespace mmc::sim
