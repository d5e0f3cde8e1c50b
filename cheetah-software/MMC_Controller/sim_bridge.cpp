#include "sim_bridge.h"

#include <fcntl.h>
#include <unistd.h>

#include <stdexcept>

#include "MMC_Controller.hpp"
#include "RobotRunner.h"
#include "Utilities/PeriodicTask.h"
#include "sim_messages.h"

namespace mmc_cs {
namespace {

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
    ToMessages(in, &spi_data_, &imu_, &cheater_, &gamepad_);
    robot_params_.control_mode = in.control_mode;

    {
      QuietStdout quiet(null_fd_);
      runner_->run();
    }

    FromMessage(spi_command_, out);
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
