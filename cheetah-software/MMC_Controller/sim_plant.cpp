#include "sim_plant.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "ControlParameters/SimulatorParameters.h"
#include "Dynamics/ActuatorModel.h"
#include "Dynamics/DynamicsSimulator.h"
#include "Dynamics/MiniCheetah.h"
#include "Dynamics/Quadruped.h"
#include "Dynamics/spatial.h"
#include "SimUtilities/IMUTypes.h"
#include "SimUtilities/ImuSimulator.h"
#include "SimUtilities/SpineBoard.h"

namespace mmc_cs {
namespace {

// Cheetah-Software's body numbering: the five virtual bodies of the floating base, the
// torso, then ab/ad, hip and knee of each leg
constexpr int kTorso = 5;
constexpr int LinkBody(int leg, int joint) { return 6 + 3 * leg + joint; }

class MitPlant final : public Plant {
 public:
  explicit MitPlant(const PlantConfig& c)
      : config_(c),
        quadruped_(buildMiniCheetah<double>()),
        model_(quadruped_.buildModel()),
        unloaded_(model_._Ibody),
        actuators_(quadruped_.buildActuatorModels()),
        sim_(model_, false),
        tau_(12),
        forces_(model_._nDof, SVec<double>::Zero()) {
    // the IMU simulator reads its noise levels once, when it is made
    imu_settings_.vectornav_imu_gyro_noise = static_cast<float>(c.gyro_noise);
    imu_settings_.vectornav_imu_accelerometer_noise = static_cast<float>(c.accel_noise);
    imu_settings_.vectornav_imu_quat_noise = static_cast<float>(c.quat_noise);
    imu_ = std::make_unique<ImuSimulator<double>>(imu_settings_, c.seed);
    if (model_._nGroundContact > PlantState::kMaxContacts) throw std::runtime_error("too many contact points");
    sim_.addCollisionPlane(c.friction, c.restitution, 0.0);
    for (const PlantBox& b : c.boxes) {
      // the box's axes in the world's, as its columns
      const double ca = std::cos(b.angle_y), sa = std::sin(b.angle_y);
      Mat3<double> R;
      R << ca, 0, sa, 0, 1, 0, -sa, 0, ca;
      sim_.addCollisionBox(c.friction, c.restitution, b.size[0], b.size[1], b.size[2],
                           Vec3<double>(b.center[0], b.center[1], b.center[2]), R);
    }
    // MIT's sim sets the homing spring every step; it starts uninitialised, and stays off
    RobotHomingInfo<double> homing{};
    homing.active_flag = false;
    sim_.setHoming(homing);
    for (int leg = 0; leg < 4; ++leg) {
      boards_[leg].init(Quadruped<float>::getSideSign(leg), leg);
      boards_[leg].cmd = &spi_command_;
      boards_[leg].data = &spi_data_;
      boards_[leg].resetData();
      boards_[leg].resetCommand();
    }
    tau_.setZero();
    const double p[3] = {0, 0, 0.3}, quat[4] = {1, 0, 0, 0}, q[12] = {};
    Reset(p, quat, q);
  }

  void Reset(const double p_W[3], const double quat_wxyz[4], const double q[12]) override {
    FBModelState<double> x;
    x.bodyOrientation = Quat<double>(quat_wxyz[0], quat_wxyz[1], quat_wxyz[2], quat_wxyz[3]);
    x.bodyPosition = Vec3<double>(p_W[0], p_W[1], p_W[2]);
    x.bodyVelocity.setZero();
    x.q = DVec<double>::Zero(12);
    x.qd = DVec<double>::Zero(12);
    for (int k = 0; k < 12; ++k) x.q[k] = q[k];
    sim_.setState(x);
    tau_.setZero();
    Read(true);
  }

  void SetLoad(const PlantLoad& load) override {
    model_._Ibody = unloaded_;
    for (int leg = 0; leg < 4; ++leg) {
      for (int joint = 0; joint < 3; ++joint) {
        const int b = LinkBody(leg, joint);
        model_._Ibody[b] = SpatialInertia<double>(Mat6<double>(unloaded_[b].getMatrix() * load.leg_scale[leg]));
      }
    }
    if (load.payload_kg > 0.0) {
      const Vec3<double> p(load.payload_p_B[0], load.payload_p_B[1], load.payload_p_B[2]);
      model_._Ibody[kTorso].addMatrix(SpatialInertia<double>(load.payload_kg, p, Mat3<double>::Zero()).getMatrix());
    }
  }

  void Step(const double tau_cmd[12], const double torque_fraction[12], const double push_W[3]) override {
    const FBModelState<double>& x = sim_.getState();
    for (int leg = 0; leg < 4; ++leg) {
      float* q[3] = {spi_data_.q_abad, spi_data_.q_hip, spi_data_.q_knee};
      float* qd[3] = {spi_data_.qd_abad, spi_data_.qd_hip, spi_data_.qd_knee};
      float* ff[3] = {spi_command_.tau_abad_ff, spi_command_.tau_hip_ff, spi_command_.tau_knee_ff};
      for (int j = 0; j < 3; ++j) {
        q[j][leg] = static_cast<float>(x.q[3 * leg + j]);
        qd[j][leg] = static_cast<float>(x.qd[3 * leg + j]);
        ff[j][leg] = static_cast<float>(tau_cmd[3 * leg + j]);
      }
      spi_command_.flags[leg] = 1;
      boards_[leg].run();
      for (int j = 0; j < 3; ++j) {
        const int k = 3 * leg + j;
        tau_[k] = actuators_[j].getTorque(boards_[leg].torque_out[j], x.qd[k]) * torque_fraction[k];
      }
    }
    // a spatial force in the world frame, about the world's origin, cleared by each step
    const Vec3<double> f(push_W[0], push_W[1], push_W[2]);
    forces_[kTorso].setZero();
    if (!f.isZero()) {
      const Vec3<double> com = model_.getPosition(kTorso, model_._Ibody[kTorso].getCOM());
      forces_[kTorso] = forceToSpatialForce(f, com);
    }
    sim_.setAllExternalForces(forces_);
    sim_.step(config_.dt_s, tau_, 0.0, 0.0);
    Read(false);
  }

  const PlantState& state() const override { return state_; }
  const PlantImu& imu() const override { return imu_data_; }

  double total_mass_kg() const override {
    double m = 0.0;
    for (size_t i = 0; i < model_._nDof; ++i) {
      m += SpatialInertia<double>(model_._Ibody[i]).getMass() + SpatialInertia<double>(model_._Irot[i]).getMass();
    }
    return m;
  }

 private:
  // The state after a step (or a reset, with no contact forces yet), and the IMU's reading.
  void Read(bool at_rest) {
    sim_.forwardKinematics();
    const FBModelState<double>& x = sim_.getState();
    for (int k = 0; k < 3; ++k) {
      state_.p_W[k] = x.bodyPosition[k];
      state_.omega_B[k] = x.bodyVelocity[k];
      state_.v_B[k] = x.bodyVelocity[3 + k];
    }
    for (int k = 0; k < 4; ++k) state_.quat_wxyz[k] = x.bodyOrientation[k];
    for (int k = 0; k < 12; ++k) {
      state_.q[k] = x.q[k];
      state_.qd[k] = x.qd[k];
      state_.tau[k] = tau_[k];
    }
    state_.n_contacts = static_cast<int>(model_._nGroundContact);
    for (int c = 0; c < state_.n_contacts; ++c) {
      const Vec3<double> f = at_rest ? Vec3<double>::Zero() : sim_.getContactForce(c);
      for (int k = 0; k < 3; ++k) {
        state_.p_contact_W[c][k] = model_._pGC[c][k];
        state_.f_contact_W[c][k] = f[k];
      }
    }
    for (int leg = 0; leg < 4; ++leg) {
      const size_t c = model_._footIndicesGC.at(leg);
      for (int k = 0; k < 3; ++k) {
        state_.p_foot_W[leg][k] = state_.p_contact_W[c][k];
        state_.f_foot_W[leg][k] = state_.f_contact_W[c][k];
      }
    }
    if (at_rest) {
      FBModelStateDerivative<double> still;
      still.dBodyVelocity.setZero();
      imu_->updateVectornav(x, still, &vectornav_);
    } else {
      imu_->updateVectornav(x, sim_.getDState(), &vectornav_);
    }
    for (int k = 0; k < 4; ++k) imu_data_.quat_xyzw[k] = vectornav_.quat[k];
    for (int k = 0; k < 3; ++k) {
      imu_data_.gyro_B[k] = vectornav_.gyro[k];
      imu_data_.accel_B[k] = vectornav_.accelerometer[k];
    }
  }

  PlantConfig config_;
  Quadruped<double> quadruped_;
  FloatingBaseModel<double> model_;
  std::vector<SpatialInertia<double>, Eigen::aligned_allocator<SpatialInertia<double>>> unloaded_;
  std::vector<ActuatorModel<double>> actuators_;
  DynamicsSimulator<double> sim_;
  SimulatorControlParameters imu_settings_;
  std::unique_ptr<ImuSimulator<double>> imu_;
  SpineBoard boards_[4];
  SpiCommand spi_command_{};
  SpiData spi_data_{};
  DVec<double> tau_;
  vectorAligned<SVec<double>> forces_;  // the push, on the torso alone
  VectorNavData vectornav_;
  PlantState state_;
  PlantImu imu_data_;
};

}  // namespace

std::unique_ptr<Plant> MakePlant(const PlantConfig& config) { return std::make_unique<MitPlant>(config); }

}  // namespace mmc_cs
