// The `mit` locomotion backend: MIT's Cheetah-Software controller (its state estimator,
// gait, convex MPC and WBC, with MMC_Controller's hook beside them) on our plant.
//
// Every physics step dt:
//   every controller_dt (2 ms): the robot's sensors, in Cheetah-Software's joint
//     convention, go to the bridge, which runs MIT's RobotRunner and MMC_Controller once;
//     the compensator stack runs inside that tick, through the hook (StackHook)
//   every step: the motor boards' law on the last command, for leg i joint j
//     tau_mit = flag_i (kp (q_des - q) + kd (qd_des - qd) + tau_ff),
//   then tau = s_j,i tau_mit in our convention (the plant's actuators clamp it).
// Joint signs s (q_mit = s q) are read from the description (mit/conventions.h).
//
// The gamepad follows the scenario's clock (MitSchedule): the control mode 0 (passive;
// MIT's start-up fold) before stand_at_s, 6 (recovery stand) before walk_at_s, 4
// (locomotion) after; the map's switch, B (off) or A (on), as map_switch presses it; the
// sticks from the velocity command (locomotion.command).
//
// The controller runs in this process (MakeMitLocomotion, backend `mit`), or as its own
// process, an `mmc_ctrl m s` that this process hosts over MIT's shared memory as MIT's
// simulator does (MakeMitCtrlLocomotion, backend `mit_ctrl`; sim_host.h).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/sensors.h"
#include "control/compensation/compensator_stack.h"
#include "control/controller.h"
#include "control/locomotion/locomotion.h"
#include "model/robot_description.h"

namespace mmc::mit {

// A press of the gamepad's map switch, held from t_s on: A (on) or B (off).
struct MapSwitch {
  double t_s = 0.0;
  bool on = false;

  template <class V>
  void Visit(V& v) {
    v("t_s", t_s, Range{0.0, 1e5}, kScheduleSecond);
    v("on", on);
  }
};

// What MIT's simulator's operator does, by the scenario's clock.
struct MitSchedule {
  double stand_at_s = 3.5;  // recovery stand from here
  double walk_at_s = 6.5;   // locomotion from here
  std::vector<MapSwitch> map_switch;  // in time order; none: A held (the map may act)

  template <class V>
  void Visit(V& v) {
    v("stand_at_s", stand_at_s, Range{0.0, 1e4}, kScheduleSecond);
    v("walk_at_s", walk_at_s, Range{0.0, 1e4}, kScheduleSecond);
    v.List("map_switch", map_switch);
  }

  int ControlMode(double t_s) const { return t_s < stand_at_s ? 0 : t_s < walk_at_s ? 6 : 4; }
  bool MapOff(double t_s) const {
    bool off = false;
    for (const MapSwitch& s : map_switch) {
      if (s.t_s <= t_s) off = !s.on;
    }
    return off;
  }
};

struct MitParams {
  // Cheetah-Software's parameter files; "" is the built tree's config/ file
  std::string robot_parameters;  // mini-cheetah-defaults.yaml
  std::string user_parameters;   // mc-mit-ctrl-user-parameters.yaml (MIT's, unchanged)
  std::string mmc_parameters;    // mmc-ctrl-parameters.yaml (MMC_Controller's)
  MitSchedule schedule;          // its fields at this section's level
  bool quiet = true;             // discard what Cheetah-Software prints to stdout

  template <class V>
  void Visit(V& v) {
    v("robot_parameters", robot_parameters);
    v("user_parameters", user_parameters);
    v("mmc_parameters", mmc_parameters);
    schedule.Visit(v);
    v("quiet", quiet);
  }
};

// The controller as its own process: the host's side. The map's settings are
// mmc_ctrl's (its --parameters file), not the scenario's.
struct MitCtrlParams {
  std::string robot_parameters;  // sent to the controller; "" is the built tree's file
  std::string user_parameters;   // likewise, MIT's user parameters
  MitSchedule schedule;
  double connect_timeout_s = 30.0;  // wall-clock wait for mmc_ctrl to attach

  template <class V>
  void Visit(V& v) {
    v("robot_parameters", robot_parameters);
    v("user_parameters", user_parameters);
    schedule.Visit(v);
    v("connect_timeout_s", connect_timeout_s, Range{0.1, 3600.0}, Fixed(kSecond, "wall-clock, the operator's"));
  }
};

// MIT's controller_dt on the Mini Cheetah, the one the backend runs at, s.
inline constexpr double kMitTickS = 0.002;

// MIT's trot, the one gait it runs here: its period from its controller_dt (10 MPC
// segments of floor(0.027 s / dt) ticks, half of them in stance), s.
double MitTrotPeriod(double controller_dt_s);

// The backend as a Controller whose OwnEstimate() is MIT's estimate, in our conventions
// (its joints from the encoders, its feet from the description's legs at them); during
// MIT's start-up, before its controller first runs, it is the true state.
// `sensors` and `truth` are read at every Update and must outlive it. Throws ConfigError
// naming `source` and the field when the backend is not built or a parameter file is bad.
std::unique_ptr<control::Controller> MakeMitLocomotion(const model::RobotDescription& robot,
                                                       const MitParams& p,
                                                       const control::LocomotionParams& loco,
                                                       bool cheater_mode, const SensorData* sensors,
                                                       const RobotState* truth,
                                                       control::CompensatorStack stack,
                                                       double physics_dt_s, const std::string& source);

// The same over an mmc_ctrl in its own process, which must attach within
// connect_timeout_s (std::runtime_error otherwise). Its map runs there, `stack` (empty)
// here: the map's forces are read back from the controller's display
// (ExternalCompensation_B). MIT's estimate stays in that process: OwnEstimate() is the
// true state throughout. A controller that stops answering for 1 s ends the run with
// std::runtime_error saying so.
std::unique_ptr<control::Controller> MakeMitCtrlLocomotion(const model::RobotDescription& robot,
                                                           const MitCtrlParams& p,
                                                           const control::LocomotionParams& loco,
                                                           bool cheater_mode, const SensorData* sensors,
                                                           const RobotState* truth,
                                                           control::CompensatorStack stack,
                                                           double physics_dt_s, const std::string& source);

}  // namespace mmc::mit
