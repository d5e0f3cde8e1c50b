// The MPC-WBIC trotting controller. Its tick, Update(), runs the stages in causal order,
// each at its declared rate against the caller's clock:
//   gait phase, command filter, ground estimate   every control period (wbic.period_s)
//   convex MPC -> stance forces                   every mpc.period_s   (about 38.5 Hz)
//   swing planner -> foot targets                 every control period
//   WBIC -> leg commands                          every control period (500 Hz)
//   compensators -> per-leg forces, offsets       each at its own period
//   leg controller -> joint torques               every physics step
// In "mpc_only" mode the WBIC is skipped, as in the MIT code: stance legs apply
// J^T (-R^T f_mpc) with Cartesian damping, swing legs a Cartesian PD on the Bezier target.
// The robot's facts (leg chains, stand pose, height, the MPC's body) come from its
// description; the controller's rigid-body quantities from MuJoCo on the nominal model.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/clock.h"
#include "common/config.h"
#include "common/robot_state.h"
#include "control/compensation/compensator_stack.h"
#include "control/controller.h"
#include "control/estimator/ground_plane.h"
#include "control/gait/gait.h"
#include "control/leg/leg_controller.h"
#include "control/mpc/convex_mpc.h"
#include "control/swing/swing.h"
#include "control/wbc/wbic.h"
#include "model/robot_description.h"

namespace mmc::control {

struct VelocityCommand {
  double vx_mps = 0.0;       // forward, in the yaw frame
  double vy_mps = 0.0;       // left
  double yaw_rate = 0.0;     // rad/s
  double start_s = 0.0;      // the command ramps linearly from zero, starting here,
  double ramp_s = 0.0;       // over this long

  template <class V>
  void Visit(V& v) {
    v("vx_mps", vx_mps, Range{-3.0, 3.0}, Fixed(kMeterPerSecond, "the experiment's command"));
    v("vy_mps", vy_mps, Range{-2.0, 2.0}, Fixed(kMeterPerSecond, "the experiment's command"));
    v("yaw_rate", yaw_rate, Range{-3.0, 3.0}, Fixed(kRadianPerSecond, "the experiment's command"));
    v("start_s", start_s, Range{0.0, 1e4}, kScheduleSecond);
    v("ramp_s", ramp_s, Range{0.0, 1e4}, kScheduleSecond);
  }
  template <class A>
  void State(A& ar) {
    ar(vx_mps)(vy_mps)(yaw_rate)(start_s)(ramp_s);
  }

  // (vx, vy, yaw rate) commanded at t_s, with the ramp.
  Vec3 At(double t_s) const;
};

// What stance damping damps towards: the foot's velocity relative to the body if the body
// moved as commanded (expected), or zero, which drags a walking robot (zero).
enum class StanceDamping { kExpected, kZero };
inline constexpr Names<StanceDamping, 2> kStanceDampingNames = {
    {{StanceDamping::kExpected, "expected"}, {StanceDamping::kZero, "zero"}}};

struct LegGains {
  std::array<double, 3> kp_joint = {3.0, 3.0, 3.0};     // N m / rad, around the WBIC targets
  std::array<double, 3> kd_joint = {1.0, 0.2, 0.2};     // N m s / rad
  double kd_stance_cartesian = 7.0;                     // N s / m
  StanceDamping stance_damping = StanceDamping::kExpected;
  std::array<double, 3> kp_swing_cartesian = {700.0, 700.0, 150.0};  // MPC-only mode
  double kd_swing_cartesian = 7.0;

  template <class V>
  void Visit(V& v) {
    v("kp_joint", kp_joint, Range{0.0, 1000.0}, kJointStiffness);
    v("kd_joint", kd_joint, Range{0.0, 100.0}, kJointDamping);
    v("kd_stance_cartesian", kd_stance_cartesian, Range{0.0, 1000.0}, kNewtonSecondPerMeter);
    v("stance_damping", stance_damping, kStanceDampingNames);
    v("kp_swing_cartesian", kp_swing_cartesian, Range{0.0, 1e4}, kNewtonPerMeter);
    v("kd_swing_cartesian", kd_swing_cartesian, Range{0.0, 1000.0}, kNewtonSecondPerMeter);
  }
};

// How the MPC's forces reach the legs: through the WBIC, or directly (MIT's MPC-only mode).
enum class LocomotionMode { kWbic, kMpcOnly };
inline constexpr Names<LocomotionMode, 2> kLocomotionModeNames = {
    {{LocomotionMode::kWbic, "wbic"}, {LocomotionMode::kMpcOnly, "mpc_only"}}};

struct LocomotionParams {
  // whose stack runs these: a name of the backends' registry (backends/registry.h), which
  // the scenario checks; the other fields are this project's stack's (`ours`)
  std::string backend = "ours";
  LocomotionMode mode = LocomotionMode::kWbic;
  GaitType gait = GaitType::kTrot;
  double gait_period_s = 0.26;
  double gait_duty = 0.5;
  double command_filter = 0.1;      // per control period: v <- (1 - a) v + a v_cmd
  double friction_mu = 0.4;         // the controller's belief, for the MPC's and WBIC's pyramids
  VelocityCommand command;
  MpcParams mpc;
  SwingParams swing;
  WbicParams wbic;
  LegGains leg;

  template <class V>
  void Visit(V& v) {
    v("backend", backend);
    v("mode", mode, kLocomotionModeNames);
    v("gait", gait, kGaitTypeNames);
    v("gait_period_s", gait_period_s, Range{0.05, 5.0}, kSecond);
    v("gait_duty", gait_duty, Range{0.05, 1.0}, kUnitless);
    v("command_filter", command_filter, Range{0.0, 1.0}, Fixed(kUnitless, "per control period, a rate that is kept"));
    v("friction_mu", friction_mu, Range{0.05, 2.0}, kUnitless);
    v.Section("command", command);
    v.Section("mpc", mpc);
    v.Section("swing", swing);
    v.Section("wbic", wbic);
    v.Section("leg", leg);
  }
};

// The MPC's body for a robot: the description's MPC mass and inertia, its COM at the
// stand pose and its trotting height; mu the friction coefficient believed in.
BodyModel BodyModelFor(const model::RobotDescription& robot, double mu);

// The safety stage's limits on the compensators' forces, from the robot's description.
CompensationLimits CompensationLimitsFor(const model::RobotDescription& robot);

class LocomotionController final : public WithState<LocomotionController, Controller> {
 public:
  // `nominal` is the controller's model (never the plant's) and `robot` its description;
  // both must outlive this. Every rate must be a whole number of physics_dt_s.
  LocomotionController(const mjModel* nominal, const model::RobotDescription& robot,
                       const LocomotionParams& params, const BodyModel& body,
                       CompensatorStack compensators, double physics_dt_s);

  void Reset(const RobotState& s) override;
  Vec12 Update(const Tick& now, const RobotState& estimate) override;
  std::array<bool, kNumLegs> TrustedFeet() const override { return gait_phase_.Settled(); }
  const CompensatorStack* compensators() const override { return &compensators_; }
  std::unique_ptr<Controller> Clone() const override {
    return std::make_unique<LocomotionController>(*this);
  }

  // Replaces the scenario's command (the viewer's arrow keys).
  void SetCommand(const VelocityCommand& c) { params_.command = c; }

  const LocomotionParams& params() const { return params_; }
  const GaitPhase& gait_phase() const { return gait_phase_; }
  const LegVectors& mpc_forces() const { return mpc_.forces(); }
  const ConvexMpc& mpc() const { return mpc_; }
  // The MPC's last command (velocities, references, footholds).
  const MpcCommand& mpc_command() const { return mpc_cmd_; }
  const GroundPlane& ground() const { return ground_; }
  const Wbic* wbic() const { return wbic_ ? &*wbic_ : nullptr; }
  // The compensators' summed output after the safety stage, as applied at the last tick.
  const CompensatorOutput& compensation() const { return compensators_.applied(); }
  int mpc_failures() const { return mpc_failures_; }
  // The first stage whose last output holds a NaN or infinity (mpc, wbic or
  // compensator NAME), or empty.
  std::string NonFiniteStage() const override;
  int wbic_failures() const { return wbic_failures_; }

  // The checkpoint's fields (common/state_io.h); the WBIC and the leg controller keep none.
  template <class A>
  void State(A& ar) {
    ar(params_.command)(gait_)(mpc_)(swing_)(ground_)(gait_phase_)(v_cmd_)(mpc_cmd_)(wbic_out_)
        (leg_cmd_)(compensators_)(mpc_failures_)(wbic_failures_);
  }

 private:
  void WholeBodyCommands(const RobotState& s);
  void MpcOnlyCommands(const RobotState& s);
  // The Cartesian damping of a stance leg: gain and target velocity.
  void StanceDamping(const RobotState& s, int leg, LegCommand* lc) const;

  // constant after construction
  LocomotionParams params_;
  Rate control_rate_, mpc_rate_;
  // components, each with its own state
  GaitScheduler gait_;
  ConvexMpc mpc_;
  SwingPlanner swing_;
  std::optional<Wbic> wbic_;     // none in mpc_only mode
  LegController leg_;
  GroundPlane ground_;
  CompensatorStack compensators_;
  // what the stages pass on
  GaitPhase gait_phase_;
  Vec3 v_cmd_ = Vec3::Zero();    // filtered (vx, vy, yaw rate), yaw frame
  MpcCommand mpc_cmd_;
  WbicOutput wbic_out_;
  LegCommands leg_cmd_{};
  int mpc_failures_ = 0, wbic_failures_ = 0;
};

}  // namespace mmc::control
