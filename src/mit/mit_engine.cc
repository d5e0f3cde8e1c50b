#include "mit/mit_engine.h"

#include <stdexcept>

#include "common/rotation.h"
#include "mit/conventions.h"
#include "model/mujoco_ptr.h"
#include "sim_plant.h"

namespace mmc::mit {
namespace {

class MitEngine final : public sim::Engine {
 public:
  MitEngine(const MitPlantParams& p, const MitEngineSetup& s)
      : robot_(*s.robot),
        index_(s.robot->index),
        sign_(JointSigns(*s.robot)),
        contact_threshold_n_(s.contact_threshold_n),
        display_(model::CopyModel(s.nominal)),
        unloaded_(model::CopyModel(s.nominal)),
        display_data_(model::MakeData(display_.get())),
        load_data_(model::MakeData(display_.get())) {
    mmc_cs::PlantConfig c;
    c.dt_s = s.physics_dt_s;
    c.friction = s.terrain->friction;
    for (const model::GroundBox& b : model::SlopeBoxes(*s.terrain)) {
      mmc_cs::PlantBox box;
      for (int k = 0; k < 3; ++k) {
        box.center[k] = b.center_m[k];
        box.size[k] = 2.0 * b.half_size_m[k];
      }
      box.angle_y = b.angle_y_rad;
      c.boxes.push_back(box);
    }
    c.restitution = p.restitution;
    c.gyro_noise = p.imu_gyro_noise_rad_s;
    c.accel_noise = p.imu_accel_noise_mps2;
    c.quat_noise = p.imu_quat_noise_rad;
    c.seed = s.seed;
    plant_ = mmc_cs::MakePlant(c);
    SetLoad(*s.load);
  }

  void Reset(const Vec3& p_WB, const Quat& q_WB, const Vec12& q) override {
    // MIT's quaternion turns world coordinates into the body's: as numbers, q_WB's
    const double p[3] = {p_WB.x(), p_WB.y(), p_WB.z()};
    const double quat[4] = {q_WB.w(), q_WB.x(), q_WB.y(), q_WB.z()};
    double q_mit[12];
    for (int k = 0; k < kNumJoints; ++k) q_mit[k] = sign_[k] * q[k];
    plant_->Reset(p, quat, q_mit);
    push_W_.setZero();
    Read();
  }

  void SetLoad(const model::LoadParams& load) override {
    model::ReapplyLoad(load, robot_, unloaded_.get(), display_.get(), load_data_.get());
    mmc_cs::PlantLoad l;
    for (int leg = 0; leg < kNumLegs; ++leg) l.leg_scale[leg] = model::LegScale(load, robot_, leg);
    l.payload_kg = load.payload_kg;
    for (int k = 0; k < 3; ++k) l.payload_p_B[k] = load.payload_pos_m[k];
    plant_->SetLoad(l);
  }

  void Step(const Vec12& tau_cmd, const Vec12& torque_fraction) override {
    double tau[12], fraction[12];
    for (int k = 0; k < kNumJoints; ++k) {
      tau[k] = sign_[k] * tau_cmd[k];
      fraction[k] = torque_fraction[k];
    }
    const double push[3] = {push_W_.x(), push_W_.y(), push_W_.z()};
    plant_->Step(tau, fraction, push);
    Read();
  }

  void SetPush(const Vec3& f_W) override { push_W_ = f_W; }
  void ReadState(RobotState* s) const override {
    const double time_s = s->time_s;
    *s = state_;
    s->time_s = time_s;
  }
  sim::RawSensors Raw() const override { return raw_; }
  const Vec12& applied_torque() const override { return state_.tau; }
  const Vec3& ground_force_W() const override { return ground_force_W_; }
  const Vec3& ground_moment_W() const override { return ground_moment_W_; }
  const mjModel* model() const override { return display_.get(); }
  const mjData* data() const override { return display_data_.get(); }
  mjData* data_for_rendering() override { return display_data_.get(); }
  // MIT's simulator keeps state that its interface does not give out (its contact
  // solver's); the entry says so, and the run driver never asks
  void SaveState(StateWriter&) const override { throw ConfigError(kNoCheckpoint); }
  void RestoreState(StateReader&) override { throw ConfigError(kNoCheckpoint); }

 private:
  static constexpr const char* kNoCheckpoint = "plant.engine: mit cannot be checkpointed";

  // The truth, the sensors, the ground's wrench and the pose shown, from the bridge.
  void Read() {
    const mmc_cs::PlantState& m = plant_->state();
    RobotState& s = state_;
    s.p_WB = Vec3(m.p_W[0], m.p_W[1], m.p_W[2]);
    s.q_WB = Quat(m.quat_wxyz[0], m.quat_wxyz[1], m.quat_wxyz[2], m.quat_wxyz[3]).normalized();
    s.R_WB = s.q_WB.toRotationMatrix();
    s.rpy = RpyFromRotation(s.R_WB);
    s.w_B = Vec3(m.omega_B[0], m.omega_B[1], m.omega_B[2]);
    s.v_B = Vec3(m.v_B[0], m.v_B[1], m.v_B[2]);
    s.v_WB = s.R_WB * s.v_B;
    s.w_WB = s.R_WB * s.w_B;
    for (int k = 0; k < kNumJoints; ++k) {
      s.q[k] = sign_[k] * m.q[k];
      s.qd[k] = sign_[k] * m.qd[k];
      s.tau[k] = sign_[k] * m.tau[k];
    }
    for (int leg = 0; leg < kNumLegs; ++leg) {
      s.p_WF[leg] = Vec3(m.p_foot_W[leg][0], m.p_foot_W[leg][1], m.p_foot_W[leg][2]);
      s.contact[leg] = m.f_foot_W[leg][2] > contact_threshold_n_;
    }
    const mmc_cs::PlantImu& imu = plant_->imu();
    raw_.q_WB = Quat(imu.quat_xyzw[3], imu.quat_xyzw[0], imu.quat_xyzw[1], imu.quat_xyzw[2]).normalized();
    raw_.gyro = Vec3(imu.gyro_B[0], imu.gyro_B[1], imu.gyro_B[2]);
    raw_.accel = Vec3(imu.accel_B[0], imu.accel_B[1], imu.accel_B[2]);
    raw_.q = s.q;
    raw_.qd = s.qd;
    raw_.tau = s.tau;
    raw_.contact = s.contact;
    Show();
    const Vec3 p_com(display_data_->subtree_com + 3 * index_.body_id);
    ground_force_W_.setZero();
    ground_moment_W_.setZero();
    for (int c = 0; c < m.n_contacts; ++c) {
      const Vec3 f(m.f_contact_W[c][0], m.f_contact_W[c][1], m.f_contact_W[c][2]);
      ground_force_W_ += f;
      ground_moment_W_ += (Vec3(m.p_contact_W[c][0], m.p_contact_W[c][1], m.p_contact_W[c][2]) - p_com).cross(f);
    }
  }

  // The robot's MJCF posed in the state: its kinematics and centres of mass.
  void Show() {
    mjData* d = display_data_.get();
    index_.WritePose(state_.p_WB, state_.q_WB, state_.q, d->qpos);
    mj_kinematics(display_.get(), d);
    mj_comPos(display_.get(), d);
  }

  const model::RobotDescription& robot_;
  const model::RobotIndex& index_;
  Vec12 sign_;
  double contact_threshold_n_;
  model::ModelPtr display_, unloaded_;
  model::DataPtr display_data_, load_data_;
  std::unique_ptr<mmc_cs::Plant> plant_;
  Vec3 push_W_ = Vec3::Zero();
  RobotState state_;
  sim::RawSensors raw_;
  Vec3 ground_force_W_ = Vec3::Zero(), ground_moment_W_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<sim::Engine> MakeMitEngine(const MitPlantParams& p, const MitEngineSetup& setup) {
  try {
    return std::make_unique<MitEngine>(p, setup);
  } catch (const std::runtime_error& e) {
    throw ConfigError(setup.source + ": field 'plant.engine': MIT's simulator: " + e.what());
  }
}

}  // namespace mmc::mit
