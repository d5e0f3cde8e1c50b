// What a simulator of Cheetah-Software's controller does with its messages, shared by the
// in-process bridge and the shared-memory host: the plain bridge types (sim_bridge.h) to
// the messages in front of MIT's RobotRunner every tick, its SpiCommand back, and its
// parameter files loaded with every parameter checked.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "ControlParameters/ControlParameters.h"
#include "SimUtilities/GamepadCommand.h"
#include "SimUtilities/IMUTypes.h"
#include "SimUtilities/SpineBoard.h"
#include "sim_bridge.h"

namespace mmc_cs {

// Loads `file` into `p` and checks that every parameter was set. Cheetah-Software reports
// a missing collection name, a foreign collection or an unknown key by throwing.
inline void LoadParameters(ControlParameters* p, const std::string& file) {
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

inline void ToMessages(const BridgeInput& in, SpiData* spi, VectorNavData* imu, CheaterState<double>* cheater,
                       GamepadCommand* gamepad) {
  for (int leg = 0; leg < 4; ++leg) {
    spi->q_abad[leg] = in.q[3 * leg];
    spi->q_hip[leg] = in.q[3 * leg + 1];
    spi->q_knee[leg] = in.q[3 * leg + 2];
    spi->qd_abad[leg] = in.qd[3 * leg];
    spi->qd_hip[leg] = in.qd[3 * leg + 1];
    spi->qd_knee[leg] = in.qd[3 * leg + 2];
    spi->flags[leg] = 1;
  }
  for (int i = 0; i < 4; ++i) imu->quat[i] = in.quat_xyzw[i];
  for (int i = 0; i < 3; ++i) {
    imu->gyro[i] = in.gyro_B[i];
    imu->accelerometer[i] = in.accel_B[i];
    cheater->position[i] = in.p_W[i];
    cheater->vBody[i] = in.v_B[i];
    cheater->omegaBody[i] = in.w_B[i];
    cheater->acceleration[i] = in.accel_B[i];
  }
  // CheaterState's orientation is (w, x, y, z)
  cheater->orientation << in.quat_xyzw[3], in.quat_xyzw[0], in.quat_xyzw[1], in.quat_xyzw[2];
  // a gamepad's x axes point right: leftward and counter-clockwise are negative there
  gamepad->leftStickAnalog << -in.v_cmd[1], in.v_cmd[0];
  gamepad->rightStickAnalog << -in.v_cmd[2], 0.f;
  gamepad->a = !in.map_off;
  gamepad->b = in.map_off;
}

inline void FromMessage(const SpiCommand& c, BridgeCommand* out) {
  for (int leg = 0; leg < 4; ++leg) {
    const float* q_des[3] = {c.q_des_abad, c.q_des_hip, c.q_des_knee};
    const float* qd_des[3] = {c.qd_des_abad, c.qd_des_hip, c.qd_des_knee};
    const float* kp[3] = {c.kp_abad, c.kp_hip, c.kp_knee};
    const float* kd[3] = {c.kd_abad, c.kd_hip, c.kd_knee};
    const float* tau[3] = {c.tau_abad_ff, c.tau_hip_ff, c.tau_knee_ff};
    for (int j = 0; j < 3; ++j) {
      out->q_des[3 * leg + j] = q_des[j][leg];
      out->qd_des[3 * leg + j] = qd_des[j][leg];
      out->kp[3 * leg + j] = kp[j][leg];
      out->kd[3 * leg + j] = kd[j][leg];
      out->tau_ff[3 * leg + j] = tau[j][leg];
    }
    out->flags[leg] = c.flags[leg];
  }
}

}  // namespace mmc_cs
