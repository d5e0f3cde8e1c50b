// The part of MIT's `sim` program that a robot's controller sees, without its window: a
// host that owns Cheetah-Software's shared memory (DEVELOPMENT_SIMULATOR_SHARED_MEMORY_NAME)
// and drives a separately started `mmc_ctrl m s` (or `mit_ctrl m s`) through it, as
// MIT's simulator does:
//   connect   mode DO_NOTHING, then poll for the robot's answer every 10 ms;
//   configure one RUN_CONTROL_PARAMETERS request per robot parameter (the robot
//             parameters' file, with use_rc 0, the cheater mode and control_mode 0),
//             then per user parameter (MIT's user parameters' file); each acknowledged;
//   tick      sensors, IMU, the true state and the gamepad in, mode RUN_CONTROLLER, wait
//             for the robot's SpiCommand; a change of control_mode is a parameter
//             request before the tick, as MIT's simulator's panel sends it;
//   close     mode EXIT.
// While alive it holds an exclusive flock(2) on the shared memory, by which `mmc_ctrl`
// tells that its host has gone. Only plain types cross (sim_bridge.h's, in
// Cheetah-Software's conventions).
//
// One host per machine at a time: the shared memory's name is MIT's, fixed.
#pragma once

#include <memory>
#include <string>

#include "sim_bridge.h"

namespace mmc_cs {

struct HostConfig {
  std::string robot_parameters;  // mini-cheetah-defaults.yaml
  std::string user_parameters;   // the controller's user parameters (MIT's file)
  bool cheater_mode = false;
  double connect_timeout_s = 30.0;  // wall-clock wait for the controller to attach
};

// Creates the shared memory and waits for a controller to attach and take its
// parameters. Throws std::invalid_argument naming the file and the parameter on a bad
// parameter file, and std::runtime_error saying what happened when no controller
// attaches in time.
// Thereafter Step throws std::runtime_error when the controller does not answer within
// 1 s (MIT's simulator's timeout; 10 s for its first tick), with the controller's own
// error message when it left one.
// estimate(): only the map's forces, from MMC_Controller's arrows (map_display.h); MIT's
// estimate stays in the controller's process (`running` stays false).
std::unique_ptr<Bridge> MakeHost(const HostConfig& config);

}  // namespace mmc_cs
