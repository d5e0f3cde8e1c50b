#include "sim/plant.h"

#include <cmath>
#include <utility>

#include "common/rotation.h"

namespace mmc::sim {

Plant::Plant(std::unique_ptr<Engine> engine, const model::RobotDescription& robot, const model::LoadParams& load,
             const PlantParams& params, std::uint64_t seed)
    : engine_(std::move(engine)), robot_(&robot), load_(load), params_(params), rng_(seed) {
  CheckParams(params_, "plant");
  const auto& mount = params_.imu_mount_rpy_rad;
  mounted_ = mount[0] != 0.0 || mount[1] != 0.0 || mount[2] != 0.0;
  R_mount_ = RotationFromRpy(Vec3(mount[0], mount[1], mount[2]));
  Reset(InitialPose{});
}

void Plant::SetLoad(const model::LoadParams& load) {
  engine_->SetLoad(load);
  load_ = load;
}

void Plant::SaveState(StateWriter& w) const {
  const model::LoadParams& l = load_;
  w(l.front_leg_mass_scale)(l.rear_leg_mass_scale)(l.leg_mass_scale)(l.payload_kg)(l.payload_pos_m);
  engine_->SaveState(w);
  w(steps_)(tau_cmd_)(rng_)(normal_)(gyro_walk_)(sensor_line_)(command_line_);
}

void Plant::RestoreState(StateReader& r) {
  model::LoadParams l;
  r(l.front_leg_mass_scale)(l.rear_leg_mass_scale)(l.leg_mass_scale)(l.payload_kg)(l.payload_pos_m);
  SetLoad(l);
  engine_->RestoreState(r);
  r(steps_)(tau_cmd_)(rng_)(normal_)(gyro_walk_)(sensor_line_)(command_line_);
  if (sensor_line_.size() != static_cast<std::size_t>(params_.sensor_delay_steps) + 1 ||
      command_line_.size() != static_cast<std::size_t>(params_.actuation_delay_steps) + 1) {
    r.Fail("the checkpoint's delays are not the scenario's");
  }
}

void Plant::Reset(const InitialPose& pose) {
  const std::size_t n = pose.leg_q_rad.size();
  if (n != 0 && n != kJointsPerLeg && n != kNumJoints) {
    throw ConfigError("initial: field 'leg_q_rad' must list " + std::to_string(kJointsPerLeg) +
                      " angles (every leg), " + std::to_string(kNumJoints) +
                      " (legs in the controller's order), or none for the stand pose");
  }
  const bool folded = pose.posture == Posture::kFolded;
  if (folded && !robot_->has_folded) {
    throw ConfigError("initial: field 'posture' is folded, but the robot YAML (" + robot_->params.name +
                      ") gives no folded_q_rad and folded_height_m");
  }
  Vec12 leg_q = folded ? robot_->folded_q : robot_->StandPose();
  for (std::size_t k = 0; k < kNumJoints && n > 0; ++k) leg_q[k] = pose.leg_q_rad[n == kNumJoints ? k : k % kJointsPerLeg];
  // a height of 0: the posture's
  const double height = pose.p_WB_m[2] > 0.0 ? pose.p_WB_m[2] : folded ? robot_->folded_height_m : robot_->body_height_m;
  const Quat q_WB(RotationFromRpy(Vec3(pose.rpy_rad[0], pose.rpy_rad[1], pose.rpy_rad[2])));
  engine_->Reset(Vec3(pose.p_WB_m[0], pose.p_WB_m[1], height), q_WB, leg_q);
  tau_cmd_.setZero();
  gyro_walk_.setZero();
  steps_ = 0;
  FillDelayLines();
}

void Plant::FillDelayLines() {
  sensor_line_.assign(static_cast<std::size_t>(params_.sensor_delay_steps) + 1, engine_->Raw());
  command_line_.assign(static_cast<std::size_t>(params_.actuation_delay_steps) + 1, Vec12::Zero());
}

void Plant::Step() {
  // the command reaches the motors actuation_delay_steps steps late
  const bool delayed = params_.actuation_delay_steps > 0;
  if (delayed) {
    command_line_.erase(command_line_.begin());
    command_line_.push_back(tau_cmd_);
  }
  Vec12 fraction = Vec12::Ones();
  if (!params_.motor_faults.empty()) {
    for (int k = 0; k < kNumJoints; ++k) fraction[k] = TorqueFraction(k);
  }
  engine_->Step(delayed ? command_line_.front() : tau_cmd_, fraction);
  ++steps_;
  if (params_.gyro_bias_walk_rad_s_per_sqrt_s > 0.0) {
    const double sigma = params_.gyro_bias_walk_rad_s_per_sqrt_s * std::sqrt(params_.physics_dt_s);
    for (int k = 0; k < 3; ++k) gyro_walk_[k] += sigma * normal_(rng_);
  }
  if (params_.sensor_delay_steps > 0) {
    sensor_line_.erase(sensor_line_.begin());
    sensor_line_.push_back(engine_->Raw());
  }
}

double Plant::TorqueFraction(int k) const {
  double fraction = 1.0;
  for (const MotorFault& f : params_.motor_faults) {
    if (f.joint == k && time() >= f.t_s) fraction *= f.torque_fraction;
  }
  return fraction;
}

void Plant::ReadState(RobotState* s) const {
  engine_->ReadState(s);
  s->time_s = time();
}

void Plant::ReadSensors(SensorData* out) {
  const PlantParams& p = params_;
  const RawSensors raw = p.sensor_delay_steps > 0 ? sensor_line_.front() : engine_->Raw();
  auto noise = [&](double sigma) {
    return Vec3(sigma * normal_(rng_), sigma * normal_(rng_), sigma * normal_(rng_));
  };
  out->time_s = time();
  const Vec3 tilt = noise(p.orientation_noise_rad);
  // a mounting error turns what the IMU reads into its own axes
  const Quat q_WI = mounted_ ? Quat(raw.q_WB * Quat(R_mount_)) : raw.q_WB;
  out->q_WB = (q_WI * Quat(Eigen::AngleAxisd(tilt.norm(), tilt.norm() > 0 ? Vec3(tilt.normalized()) : Vec3::UnitX()))).normalized();
  const Vec3 gyro = mounted_ ? Vec3(R_mount_.transpose() * raw.gyro) : raw.gyro;
  const Vec3 accel = mounted_ ? Vec3(R_mount_.transpose() * raw.accel) : raw.accel;
  out->gyro_B = gyro + noise(p.gyro_noise_rad_s);
  out->accel_B = accel + noise(p.accel_noise_mps2);
  const Vec3 bias(p.gyro_bias_rad_s[0], p.gyro_bias_rad_s[1], p.gyro_bias_rad_s[2]);
  if (!bias.isZero() || p.gyro_bias_walk_rad_s_per_sqrt_s > 0.0) out->gyro_B += bias + gyro_walk_;
  out->q = raw.q;
  out->qd = raw.qd;
  if (p.encoder_counts_per_rev > 0.0) {
    const double count = 2.0 * M_PI / p.encoder_counts_per_rev;
    for (int k = 0; k < kNumJoints; ++k) out->q[k] = count * std::round(raw.q[k] / count);
  }
  for (int k = 0; k < kNumJoints; ++k) {
    if (p.encoder_noise_rad > 0.0) out->q[k] += p.encoder_noise_rad * normal_(rng_);
    if (p.encoder_rate_noise_rad_s > 0.0) out->qd[k] += p.encoder_rate_noise_rad_s * normal_(rng_);
  }
  out->tau = raw.tau;
  out->contact = raw.contact;
}

PlantParams RealisticPlant(double physics_dt_s) {
  PlantParams p;
  p.profile = PlantProfile::kRealistic;
  p.physics_dt_s = physics_dt_s;
  // MIT's simulator's IMU noise (its vectornav_imu_* defaults)
  p.gyro_noise_rad_s = 0.005;
  p.accel_noise_mps2 = 0.005;
  p.orientation_noise_rad = 0.003;
  p.gyro_bias_walk_rad_s_per_sqrt_s = 1e-4;
  // a 14-bit encoder on each motor, through the 6:1 gearbox of the ab/ad and hip joints
  p.encoder_counts_per_rev = 16384.0 * 6.0;
  // the 500 Hz control period
  p.sensor_delay_steps = static_cast<int>(std::lround(0.002 / physics_dt_s));
  p.actuation_delay_steps = p.sensor_delay_steps;
  return p;
}

bool PlantParams::SensorFaults() const {
  const auto nonzero = [](const std::array<double, 3>& a) { return a[0] != 0.0 || a[1] != 0.0 || a[2] != 0.0; };
  return nonzero(gyro_bias_rad_s) || gyro_bias_walk_rad_s_per_sqrt_s > 0.0 || nonzero(imu_mount_rpy_rad) ||
         encoder_counts_per_rev > 0.0 || encoder_noise_rad > 0.0 || encoder_rate_noise_rad_s > 0.0 ||
         sensor_delay_steps > 0;
}

}  // namespace mmc::sim
