#include "MMC_Controller.hpp"

#include <cmath>

#include "map_display.h"

MMC_Controller::MMC_Controller(mmc_cs::LegForceHook* hook) : MIT_Controller(), hook_(hook) {}

bool MMC_Controller::inLocomotion() const {
  return _controlFSM->currentState->stateName == FSM_StateName::LOCOMOTION;
}

void MMC_Controller::FillHookInput() {
  const StateEstimate<float>& s = *_stateEstimate;
  in_.dt_s = _controlParameters->controller_dt;
  in_.time_s = static_cast<double>(ticks_) * in_.dt_s;
  for (int i = 0; i < 3; ++i) {
    in_.p_W[i] = s.position[i];
    in_.v_W[i] = s.vWorld[i];
    in_.w_B[i] = s.omegaBody[i];
    // rBody maps W coordinates into B: R_WB is its transpose
    for (int j = 0; j < 3; ++j) in_.R_WB[i][j] = s.rBody(j, i);
  }
  for (int leg = 0; leg < 4; ++leg) {
    const Vec3<float> p_BF = _quadruped->getHipLocation(leg) + _legController->datas[leg].p;
    for (int i = 0; i < 3; ++i) in_.p_BF[leg][i] = p_BF[i];
    in_.stance[leg] = s.contactEstimate[leg] > 0.f;
  }
  // the gait's cycle from FR's touchdowns: MIT's gaits differ in their segment counts
  if (in_.stance[0] && !was_fr_stance_) {
    if (fr_touchdown_s_ >= 0.0) in_.gait_period_s = in_.time_s - fr_touchdown_s_;
    fr_touchdown_s_ = in_.time_s;
  }
  was_fr_stance_ = in_.stance[0];
  in_.cycle_phase = 0.0;
  if (in_.gait_period_s > 0.0 && fr_touchdown_s_ >= 0.0) {
    in_.cycle_phase = std::fmod((in_.time_s - fr_touchdown_s_) / in_.gait_period_s, 1.0);
  }
  // a gamepad's x axes point right: leftward and counter-clockwise are negative there
  in_.v_cmd[0] = _desiredStateCommand->leftAnalogStick[1];
  in_.v_cmd[1] = -_desiredStateCommand->leftAnalogStick[0];
  in_.v_cmd[2] = -_desiredStateCommand->rightAnalogStick[0];
}

void MMC_Controller::runController() {
  MIT_Controller::runController();
  if (_driverCommand->b) switched_off_ = true;
  if (_driverCommand->a) switched_off_ = false;
  FillHookInput();
  ++ticks_;
  const bool on = hook_ && mmcParameters_.mmc_enable > 0.5 && !switched_off_ && inLocomotion();
  if (on && !active_) hook_->Reset(in_);
  active_ = on;
  if (!active_) {
    for (auto& f : f_B_) f[0] = f[1] = f[2] = 0.0;
    return;
  }
  hook_->Compute(in_, f_B_);
  for (int leg = 0; leg < 4; ++leg) {
    if (!in_.stance[leg]) {
      f_B_[leg][0] = f_B_[leg][1] = f_B_[leg][2] = 0.0;
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      _legController->commands[leg].forceFeedForward[i] += static_cast<float>(f_B_[leg][i]);
    }
  }
  if (_visualizationData) mmc_cs::DrawMapForces(in_, f_B_, _visualizationData);
}
