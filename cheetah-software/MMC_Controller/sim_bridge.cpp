#include "sim_bridge.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "MMC_Controller.hpp"
#include "RobotRunner.h"
#include "Utilities/PeriodicTask.h"

namespace mmc_cs {
namespace {

// Loads `file` into `p` and checks that every parameter was set. Cheetah-Software reports
// a missing collection name, a foreign collection or an unknown key by throwing.
void LoadParameters(ControlParameters* p, const std::string& file) {
  try {
    p->initializeFromYamlFile(file);
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": not a valid parameter file for this controller (" + std::string(e.what()) + ")");
  }
  if (!p->isFullyInitialized()) {
    throw std::runtime_error(file + ": parameters not set: " + p->generateUnitializedList());
  }
}

// While alive, points stdout at `null_fd` (none for -1): Cheetah-Software reports its
// state changes there, where the simulation writes its own results.
class QuietStdout {
 public:
  explicit QuietStdout(int null_fd) {
    if (null_fd < 0) return;
    std::fflush(stdout);
    saved_ = dup(STDOUT_FILENO);
    if (saved_ < 0 || dup2(null_fd, STDOUT_FILENO) < 0) throw std::runtime_error("cannot redirect stdout");
  }
  ~QuietStdout() {
    if (saved_ < 0) return;
    std::fflush(stdout);
    dup2(saved_, STDOUT_FILENO);
    close(saved_);
  }
  QuietStdout(const QuietStdout&) = delete;
  QuietStdout& operator=(const QuietStdout&) = delete;

 private:
  int saved_ = -1;
};

class SimBridge final : public Bridge {
 public:
  SimBridge(const BridgeConfig& c, LegForceHook* hook)
      : null_fd_(c.quiet ? open("/dev/null", O_WRONLY) : -1), controller_(hook) {
    QuietStdout quiet(null_fd_);
    LoadParameters(&robot_params_, c.robot_parameters);
    LoadParameters(controller_.getUserControlParameters(), c.user_parameters);
    LoadParameters(&controller_.mmcParameters(), c.mmc_parameters);
    // the simulation drives the sticks and the mode; a real robot reads its RC
    robot_params_.use_rc = 0;
    robot_params_.cheater_mode = c.cheater_mode ? 1 : 0;
    robot_params_.control_mode = 0;
    runner_ = std::make_unique<RobotRunner>(&controller_, &tasks_, robot_params_.controller_dt,
                                            "robot-control");
    runner_->driverCommand = &gamepad_;
    runner_->robotType = RobotType::MINI_CHEETAH;
    runner_->vectorNavData = &imu_;
    runner_->cheaterState = &cheater_;
    runner_->spiData = &spi_data_;
    runner_->spiCommand = &spi_command_;
    runner_->controlParameters = &robot_params_;
    runner_->visualizationData = &visualization_;
    runner_->cheetahMainVisualization = &main_visualization_;
    runner_->init();
  }

  void Step(const BridgeInput& in, BridgeCommand* out) override {
    for (int leg = 0; leg < 4; ++leg) {
      spi_data_.q_abad[leg] = in.q[3 * leg];
      spi_data_.q_hip[leg] = in.q[3 * leg + 1];
      spi_data_.q_knee[leg] = in.q[3 * leg + 2];
      spi_data_.qd_abad[leg] = in.qd[3 * leg];
      spi_data_.qd_hip[leg] = in.qd[3 * leg + 1];
      spi_data_.qd_knee[leg] = in.qd[3 * leg + 2];
      spi_data_.flags[leg] = 1;
    }
    for (int i = 0; i < 4; ++i) imu_.quat[i] = in.quat_xyzw[i];
    for (int i = 0; i < 3; ++i) {
      imu_.gyro[i] = in.gyro_B[i];
      imu_.accelerometer[i] = in.accel_B[i];
      cheater_.position[i] = in.p_W[i];
      cheater_.vBody[i] = in.v_B[i];
      cheater_.omegaBody[i] = in.w_B[i];
      cheater_.acceleration[i] = in.accel_B[i];
    }
    // CheaterState's orientation is (w, x, y, z)
    cheater_.orientation << in.quat_xyzw[3], in.quat_xyzw[0], in.quat_xyzw[1], in.quat_xyzw[2];
    // a gamepad's x axes point right: leftward and counter-clockwise are negative there
    gamepad_.leftStickAnalog << -in.v_cmd[1], in.v_cmd[0];
    gamepad_.rightStickAnalog << -in.v_cmd[2], 0.f;
    gamepad_.a = !in.map_off;
    gamepad_.b = in.map_off;
    robot_params_.control_mode = in.control_mode;

    {
      QuietStdout quiet(null_fd_);
      runner_->run();
    }

    for (int leg = 0; leg < 4; ++leg) {
      const float* q_des[3] = {spi_command_.q_des_abad, spi_command_.q_des_hip, spi_command_.q_des_knee};
      const float* qd_des[3] = {spi_command_.qd_des_abad, spi_command_.qd_des_hip, spi_command_.qd_des_knee};
      const float* kp[3] = {spi_command_.kp_abad, spi_command_.kp_hip, spi_command_.kp_knee};
      const float* kd[3] = {spi_command_.kd_abad, spi_command_.kd_hip, spi_command_.kd_knee};
      const float* tau[3] = {spi_command_.tau_abad_ff, spi_command_.tau_hip_ff, spi_command_.tau_knee_ff};
      for (int j = 0; j < 3; ++j) {
        out->q_des[3 * leg + j] = q_des[j][leg];
        out->qd_des[3 * leg + j] = qd_des[j][leg];
        out->kp[3 * leg + j] = kp[j][leg];
        out->kd[3 * leg + j] = kd[j][leg];
        out->tau_ff[3 * leg + j] = tau[j][leg];
      }
      out->flags[leg] = spi_command_.flags[leg];
    }
    Publish();
  }

  ~SimBridge() override {
    {
      QuietStdout quiet(null_fd_);
      runner_.reset();
    }
    if (null_fd_ >= 0) close(null_fd_);
  }

  const BridgeEstimate& estimate() const override { return estimate_; }
  double dt_s() const override { return robot_params_.controller_dt; }

 private:
  void Publish() {
    const HookInput& h = controller_.hookInput();
    estimate_.running = controller_.running();
    for (int i = 0; i < 3; ++i) {
      estimate_.p_W[i] = static_cast<float>(h.p_W[i]);
      estimate_.v_W[i] = static_cast<float>(h.v_W[i]);
      estimate_.w_B[i] = static_cast<float>(h.w_B[i]);
      for (int j = 0; j < 3; ++j) estimate_.R_WB[i][j] = static_cast<float>(h.R_WB[i][j]);
    }
    for (int leg = 0; leg < 4; ++leg) {
      estimate_.contact[leg] = h.stance[leg] ? 1.f : 0.f;
      for (int i = 0; i < 3; ++i) estimate_.f_B[leg][i] = controller_.appliedForces()[leg][i];
    }
    estimate_.map_active = controller_.mapActive();
    estimate_.gait_period_s = h.gait_period_s;
    estimate_.locomotion = controller_.inLocomotion();
  }

  int null_fd_;
  PeriodicTaskManager tasks_;
  MMC_Controller controller_;
  RobotControlParameters robot_params_;
  GamepadCommand gamepad_;
  VectorNavData imu_;
  CheaterState<double> cheater_;
  SpiData spi_data_{};
  SpiCommand spi_command_{};
  VisualizationData visualization_;
  CheetahVisualization main_visualization_;
  std::unique_ptr<RobotRunner> runner_;
  BridgeEstimate estimate_;
};

}  // namespace

std::unique_ptr<Bridge> MakeBridge(const BridgeConfig& config, LegForceHook* hook) {
  return std::make_unique<SimBridge>(config, hook);
}

}  // namespace mmc_cs
