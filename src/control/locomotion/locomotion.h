// The MPC-WBIC trotting controller: gait scheduler, convex MPC, swing planner, WBIC and
// leg controller, each at its own declared rate, driven by the runner's clock:
//   UpdateMpc   every mpc.period_s   (about 38.5 Hz)
//   UpdateWbic  every wbic.period_s  (500 Hz): gait phase, footsteps, WBIC, leg commands
//   LegTorque   every physics step:  PD + feed-forward, plus any extra stance-foot force
// In "mpc_only" mode the WBIC is skipped, as in the MIT code: stance legs apply
// J^T (-R^T f_mpc) with Cartesian damping, swing legs a Cartesian PD on the Bezier target.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "common/config.h"
#include "common/robot_state.h"
#include "control/estimator/ground_plane.h"
#include "control/gait/gait.h"
#include "control/leg/leg_controller.h"
#include "control/mpc/convex_mpc.h"
#include "control/swing/swing.h"
#include "control/wbc/wbic.h"

namespace mmc::control {

struct VelocityCommand {
  double vx_mps = 0.0;       // forward, in the yaw frame
  double vy_mps = 0.0;       // left
  double yaw_rate = 0.0;     // rad/s
  double start_s = 0.0;      // the command ramps linearly from zero, starting here,
  double ramp_s = 0.0;       // over this long

  template <class V>
  void Visit(V& v) {
    v("vx_mps", vx_mps, Range{-3.0, 3.0});
    v("vy_mps", vy_mps, Range{-2.0, 2.0});
    v("yaw_rate", yaw_rate, Range{-3.0, 3.0});
    v("start_s", start_s, Range{0.0, 1e4});
    v("ramp_s", ramp_s, Range{0.0, 1e4});
  }
};

struct LegGains {
  std::array<double, 3> kp_joint = {3.0, 3.0, 3.0};     // N m / rad, around the WBIC targets
  std::array<double, 3> kd_joint = {1.0, 0.2, 0.2};     // N m s / rad
  double kd_stance_cartesian = 7.0;                     // N s / m
  std::array<double, 3> kp_swing_cartesian = {700.0, 700.0, 150.0};  // MPC-only mode
  double kd_swing_cartesian = 7.0;

  template <class V>
  void Visit(V& v) {
    v("kp_joint", kp_joint, Range{0.0, 1000.0});
    v("kd_joint", kd_joint, Range{0.0, 100.0});
    v("kd_stance_cartesian", kd_stance_cartesian, Range{0.0, 1000.0});
    v("kp_swing_cartesian", kp_swing_cartesian, Range{0.0, 1e4});
    v("kd_swing_cartesian", kd_swing_cartesian, Range{0.0, 1000.0});
  }
};

struct LocomotionParams {
  std::string mode = "wbic";        // wbic | mpc_only
  std::string gait = "trot";        // stand | trot | pace | bound
  double gait_period_s = 0.26;
  double gait_duty = 0.5;
  double command_filter = 0.1;      // per WBIC tick: v <- (1 - a) v + a v_cmd
  VelocityCommand command;
  MpcParams mpc;
  SwingParams swing;
  WbicParams wbic;
  LegGains leg;

  template <class V>
  void Visit(V& v) {
    v("mode", mode, Choices{"wbic", "mpc_only"});
    v("gait", gait, Choices{"stand", "trot", "pace", "bound"});
    v("gait_period_s", gait_period_s, Range{0.05, 5.0});
    v("gait_duty", gait_duty, Range{0.05, 1.0});
    v("command_filter", command_filter, Range{0.0, 1.0});
    v.Section("command", command);
    v.Section("mpc", mpc);
    v.Section("swing", swing);
    v.Section("wbic", wbic);
    v.Section("leg", leg);
  }
};

class LocomotionController {
 public:
  // `nominal` is the controller's model (never the plant's); it must outlive this.
  LocomotionController(const mjModel* nominal, const LocomotionParams& params);

  void Reset(const RobotState& s);

  void UpdateMpc(const RobotState& s);
  void UpdateWbic(const RobotState& s);
  // Joint torque command for this physics step. extra_f_B: a force per leg, in B, in the
  // leg controller's convention (the force the foot applies), added on stance legs only.
  Vec12 LegTorque(const RobotState& s, const LegVectors& extra_f_B) const;

  // Replaces the scenario's command (the viewer's arrow keys).
  void SetCommand(const VelocityCommand& c) { params_.command = c; }

  double mpc_period_s() const { return params_.mpc.period_s; }
  double wbic_period_s() const { return params_.wbic.period_s; }
  const LocomotionParams& params() const { return params_; }
  const std::array<bool, kNumLegs>& stance() const { return stance_; }
  // Stance feet away from the impacts of touchdown and lift-off (the middle 80% of
  // stance): the ones a state estimator should trust.
  std::array<bool, kNumLegs> SettledStance() const;
  const LegVectors& mpc_forces() const { return mpc_.forces(); }
  const ConvexMpc& mpc() const { return mpc_; }
  const GroundPlane& ground() const { return ground_; }
  const Wbic* wbic() const { return wbic_.get(); }
  int mpc_failures() const { return mpc_failures_; }
  int wbic_failures() const { return wbic_failures_; }

 private:
  Vec3 CommandNow(double t_s) const;

  LocomotionParams params_;
  GaitScheduler gait_;
  ConvexMpc mpc_;
  SwingPlanner swing_;
  std::unique_ptr<Wbic> wbic_;
  GroundPlane ground_;
  std::array<bool, kNumLegs> stance_{};
  std::array<LegPhase, kNumLegs> phase_{};
  LegCommands leg_cmd_{};
  WbicOutput wbic_out_;
  Vec3 v_cmd_filtered_ = Vec3::Zero();  // (vx, vy, yaw rate), yaw frame
  Vec3 v_des_W_ = Vec3::Zero();
  int mpc_failures_ = 0, wbic_failures_ = 0;
};

}  // namespace mmc::control
