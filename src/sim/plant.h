// The simulated robot: a physics engine (sim/engine.h; MuJoCo, or another that
// `plant.engine` names) with the load applied and the motors in the loop, and around it
// what a real robot adds between its controller and its body: the delays, the sensors'
// noise, bias, mounting and resolution, and weak motors.
#pragma once

#include <cstdint>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "common/robot_state.h"
#include "common/sensors.h"
#include "common/state_io.h"
#include "model/load.h"
#include "model/robot_description.h"
#include "sim/engine.h"

namespace mmc::sim {

// A weak or overheated motor: from t_s on, joint `joint` (legs in the controller's order
// FR, FL, HR, HL, each ab/ad, hip, knee) delivers `torque_fraction` of what its motor
// model gives.
struct MotorFault {
  int joint = 0;
  double torque_fraction = 1.0;
  double t_s = 0.0;

  template <class V>
  void Visit(V& v) {
    v("joint", joint, Range{0, kNumJoints - 1}, kCount);
    v("torque_fraction", torque_fraction, Range{0.0, 1.0}, kUnitless);
    v("t_s", t_s, Range{0.0, 1e5}, kScheduleSecond);
  }
};

// A push on the torso at its centre of mass: force_n from t_s for duration_s, in the body
// frame (it turns with the torso) or in the world frame.
enum class PushFrame { kBody, kWorld };
inline constexpr Names<PushFrame, 2> kPushFrameNames = {{{PushFrame::kBody, "body"}, {PushFrame::kWorld, "world"}}};
struct PushEvent {
  double t_s = 0.0;
  double duration_s = 0.1;
  std::array<double, 3> force_n = {0.0, 0.0, 0.0};
  PushFrame frame = PushFrame::kBody;

  template <class V>
  void Visit(V& v) {
    v("t_s", t_s, Range{0.0, 1e5}, kScheduleSecond);
    v("duration_s", duration_s, Range{1e-4, 100.0}, kScheduleSecond);
    v("force_n", force_n, Range{-1e5, 1e5}, Fixed(kNewton, "the experiment's push, as stated"), Labels{"x", "y", "z"});
    v("frame", frame, kPushFrameNames);
  }
};

// `realistic` stands for the Mini Cheetah's sensor and motor levels (RealisticPlant), under
// whatever the scenario's plant section gives itself.
enum class PlantProfile { kIdeal, kRealistic };
inline constexpr Names<PlantProfile, 2> kPlantProfileNames = {
    {{PlantProfile::kIdeal, "ideal"}, {PlantProfile::kRealistic, "realistic"}}};

// The sensors and motors as a real robot has them; every fault is off by default. They
// reach the controller through the sensors, so through an estimator (estimator.type:
// kalman, or the mit backend's own), never through the ground truth.
struct PlantParams {
  PlantProfile profile = PlantProfile::kIdeal;
  // the physics: a name of the plants' registry (plants/registry.h), which checks it
  std::string engine = "mujoco";
  double physics_dt_s = 0.0005;      // the engine's step, s
  double contact_threshold_n = 1.0;  // foot touch force above which the foot is in contact
  // white noise on the IMU readings (standard deviations); the seed is the scenario's
  double gyro_noise_rad_s = 0.0;
  double accel_noise_mps2 = 0.0;
  double orientation_noise_rad = 0.0;
  // the gyro's bias: a constant, rad/s in the IMU frame, and a random walk of this
  // density, b(t + dt) = b(t) + sigma sqrt(dt) n, n ~ N(0, I)
  std::array<double, 3> gyro_bias_rad_s = {0.0, 0.0, 0.0};
  double gyro_bias_walk_rad_s_per_sqrt_s = 0.0;
  // the IMU mounted turned from the torso's axes by this roll, pitch, yaw (a mounting
  // error, rad): it reads q_WB R_mount, and the gyro and accelerometer in its own axes
  std::array<double, 3> imu_mount_rpy_rad = {0.0, 0.0, 0.0};
  // the joint encoders: counts per joint revolution (0: exact), and white noise on the
  // angles, rad, and on the rates, rad/s
  double encoder_counts_per_rev = 0.0;
  double encoder_noise_rad = 0.0;
  double encoder_rate_noise_rad_s = 0.0;
  // whole physics steps between the plant and what the controller reads, and between the
  // controller's command and the motors
  int sensor_delay_steps = 0;
  int actuation_delay_steps = 0;
  std::vector<MotorFault> motor_faults;

  template <class V>
  void Visit(V& v) {
    v("profile", profile, kPlantProfileNames);
    v("engine", engine);
    v("physics_dt_s", physics_dt_s, Range{1e-5, 0.005}, Fixed(kSecond, "the integrator's step"));
    v("contact_threshold_n", contact_threshold_n, Range{0.0, 100.0}, kNewton);
    v("gyro_noise_rad_s", gyro_noise_rad_s, Range{0.0, 1.0}, SensorSpec(kRadianPerSecond));
    v("accel_noise_mps2", accel_noise_mps2, Range{0.0, 10.0}, SensorSpec(kMeterPerSecondSquared));
    v("orientation_noise_rad", orientation_noise_rad, Range{0.0, 0.2}, SensorSpec(kRadian));
    v("gyro_bias_rad_s", gyro_bias_rad_s, Range{-0.5, 0.5}, SensorSpec(kRadianPerSecond), Labels{"x", "y", "z"});
    v("gyro_bias_walk_rad_s_per_sqrt_s", gyro_bias_walk_rad_s_per_sqrt_s, Range{0.0, 0.1},
      SensorSpec(Unit{0, 0, -1.5, 0, "rad/s/sqrt(s)"}));
    v("imu_mount_rpy_rad", imu_mount_rpy_rad, Range{-0.2, 0.2}, SensorSpec(kRadian), Labels{"roll", "pitch", "yaw"});
    v("encoder_counts_per_rev", encoder_counts_per_rev, Range{0.0, 1e9}, SensorSpec(kCount));
    v("encoder_noise_rad", encoder_noise_rad, Range{0.0, 0.1}, SensorSpec(kRadian));
    v("encoder_rate_noise_rad_s", encoder_rate_noise_rad_s, Range{0.0, 10.0}, SensorSpec(kRadianPerSecond));
    v("sensor_delay_steps", sensor_delay_steps, Range{0, 100}, SensorSpec(kCount));
    v("actuation_delay_steps", actuation_delay_steps, Range{0, 100}, Fixed(kCount, "the motor boards'"));
    v.List("motor_faults", motor_faults);
  }

  // Whether a field that reaches the controller only through its sensors is set.
  bool SensorFaults() const;
};

// The fields `profile: realistic` sets (docs/MODEL.md gives each one's source): the IMU's
// white noise and its gyro's bias walk, the encoders' resolution and one control period
// (2 ms, in whole steps of physics_dt_s) of delay each way.
PlantParams RealisticPlant(double physics_dt_s);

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
    v("p_WB_m", p_WB_m, Range{-100.0, 100.0},
      Fixed(kMeter, "the experiment's start; a height of 0 is the posture's own"));
    v("rpy_rad", rpy_rad, Range{-3.2, 3.2}, kRadian);
    v("leg_q_rad", leg_q_rad, Range{-3.2, 3.2}, kRadian);
  }
};

class Plant {
 public:
  // The engine that `plant.engine` names (plants/registry.h makes it); `robot` describes
  // the robot it steps and must outlive the plant. The seed is the noises'.
  Plant(std::unique_ptr<Engine> engine, const model::RobotDescription& robot, const model::LoadParams& load,
        const PlantParams& params, std::uint64_t seed = 1);

  // Throws ConfigError unless leg_q_rad has 0, 3 or 12 angles.
  void Reset(const InitialPose& pose);

  // Changes the load at run time (the viewer's key): the plant's masses go back to the
  // nominal model's and the new load is applied; the state is kept.
  void SetLoad(const model::LoadParams& load);
  const model::LoadParams& load() const { return load_; }

  // Joint torques to request from the motors until the next command, N m.
  void SetTorqueCommand(const Vec12& tau_cmd) { tau_cmd_ = tau_cmd; }

  // One physics step: the command as actuation_delay_steps steps ago, through the
  // engine's motor model and the motor faults, then the engine's dynamics.
  void Step();

  // The true state, in the conventions of RobotState.
  void ReadState(RobotState* state) const;

  // The sensors: the engine's IMU, encoders and touch as they were sensor_delay_steps
  // steps ago, with the configured bias, mounting, quantisation and noise.
  void ReadSensors(SensorData* sensors);

  // A force on the torso at its centre of mass, N in W, until changed (a push).
  void SetPush(const Vec3& f_W) { engine_->SetPush(f_W); }

  // Exact simulated time: steps x dt, not an accumulated sum.
  double time() const { return static_cast<double>(steps_) * params_.physics_dt_s; }
  const Vec12& applied_torque() const { return engine_->applied_torque(); }
  // The ground's force on the robot over the last step, N, in W, and its moment about
  // the robot's whole-body centre of mass, N m, in W: the truth that a single-rigid-body
  // plan is checked against.
  const Vec3& ground_force_W() const { return engine_->ground_force_W(); }
  const Vec3& ground_moment_W() const { return engine_->ground_moment_W(); }
  const model::RobotIndex& index() const { return robot_->index; }
  // The MuJoCo model and data that show the plant (Engine::model).
  const mjModel* model() const { return engine_->model(); }
  const mjData* data() const { return engine_->data(); }
  mjData* data_for_rendering() { return engine_->data_for_rendering(); }
  const PlantParams& params() const { return params_; }

  // Its state for a checkpoint: the load, the engine's state, the clock, the command,
  // the noises' generator and the delay lines.
  void SaveState(StateWriter& w) const;
  void RestoreState(StateReader& r);

 private:
  // The share of joint k's torque its motor delivers now (motor_faults), 1 for a healthy one.
  double TorqueFraction(int k) const;
  // the delay lines' first entries: the state as it is now, the command zero
  void FillDelayLines();

  std::unique_ptr<Engine> engine_;
  const model::RobotDescription* robot_;
  model::LoadParams load_;
  PlantParams params_;
  std::int64_t steps_ = 0;
  Vec12 tau_cmd_ = Vec12::Zero();
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vec3 gyro_walk_ = Vec3::Zero();  // the gyro bias's random walk, rad/s
  Mat3 R_mount_ = Mat3::Identity();
  bool mounted_ = false;           // imu_mount_rpy_rad is not zero
  // delay lines, oldest first: the raw sensors (sensor_delay_steps + 1 entries) and the
  // commands (actuation_delay_steps + 1)
  std::vector<RawSensors> sensor_line_;
  std::vector<Vec12> command_line_;
};

}  // namespace mmc::sim
