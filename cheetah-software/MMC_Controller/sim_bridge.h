// MMC_Controller as a simulation steps it: MIT's RobotRunner (its state estimator, its
// FSM) and MMC_Controller, fed a robot's sensors every controller tick, never started as
// a real-time task. Only plain types cross, in Cheetah-Software's conventions: legs 0 FR,
// 1 FL, 2 HR, 3 HL; joints abad (about +x), hip and knee (about -y), joint-side, rad.
//
// One bridge per process: MIT's convex MPC keeps its working data in globals.
#pragma once

#include <memory>
#include <string>

#include "leg_force_hook.h"

namespace mmc_cs {

struct BridgeConfig {
  std::string robot_parameters;  // a robot-parameters file (mini-cheetah-defaults.yaml)
  std::string user_parameters;   // MIT's user-parameters file
  std::string mmc_parameters;    // MMC_Controller's file
  bool cheater_mode = false;     // the simulator's true state instead of MIT's estimator
  bool quiet = true;             // discard what Cheetah-Software prints to stdout
};

struct BridgeInput {
  float q[12] = {}, qd[12] = {};  // per leg (abad, hip, knee)
  float quat_xyzw[4] = {0, 0, 0, 1};  // IMU orientation, body to world
  float gyro_B[3] = {};               // rad/s
  float accel_B[3] = {};              // specific force, m/s^2 (+9.81 on z at rest)
  // cheater mode only: the true state
  float p_W[3] = {}, v_B[3] = {}, w_B[3] = {};
  float v_cmd[3] = {};  // forward, left (m/s), yaw rate (rad/s, counter-clockwise): the sticks
  int control_mode = 0;  // 0 passive, 6 recovery stand, 4 locomotion, ...
  bool map_off = false;  // the gamepad's B (true) or A (false), held this tick
};

struct BridgeCommand {
  float q_des[12] = {}, qd_des[12] = {}, kp[12] = {}, kd[12] = {}, tau_ff[12] = {};
  int flags[4] = {};  // 1: the leg's motors are enabled
};

struct BridgeEstimate {
  // the controller runs (after MIT's start-up): the estimate is valid (a host, whose
  // controller runs elsewhere, leaves it false; its map_active and f_B are valid)
  bool running = false;
  float p_W[3] = {}, v_W[3] = {}, w_B[3] = {};
  float R_WB[3][3] = {};
  float contact[4] = {};  // MIT's contact estimate: > 0 in stance
  bool locomotion = false;  // the FSM is in its locomotion state
  bool map_active = false;
  double f_B[4][3] = {};      // the map's forces applied this tick
  double gait_period_s = 0.0;  // as MMC_Controller measures it (0 until known)
};

class Bridge {
 public:
  virtual ~Bridge() = default;
  // One controller tick (controller_dt of the robot parameters).
  virtual void Step(const BridgeInput& in, BridgeCommand* out) = 0;
  virtual const BridgeEstimate& estimate() const = 0;
  virtual double dt_s() const = 0;
};

// Throws std::runtime_error naming the file and the parameter on a bad parameter file.
std::unique_ptr<Bridge> MakeBridge(const BridgeConfig& config, LegForceHook* hook);

}  // namespace mmc_cs
