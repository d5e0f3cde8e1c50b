#include "mit/mit_locomotion.h"

#include <atomic>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "mit/conventions.h"
#include "mit/stack_hook.h"
#include "sim_bridge.h"
#include "sim_host.h"

namespace mmc::mit {
namespace {

// The description puts the legs in the controller's order by their hips (FR, FL, HR, HL),
// which is Cheetah-Software's: leg k is leg k on both sides.
constexpr LegPermutation kSameLegs = {0, 1, 2, 3};

constexpr const char* kNoCheckpoint =
    "locomotion.backend: mit cannot be copied or checkpointed (MIT's controller keeps its "
    "state in globals); use backend ours for checkpoints";

// MIT's convex MPC keeps its working data (its last solution among them) in globals,
// which a second instance would inherit: one instance in this process, ever.
void ClaimProcess(const std::string& source) {
  static std::atomic<bool> used{false};
  if (used.exchange(true)) {
    throw ConfigError(source + ": field 'locomotion.backend': the mit backend runs once per process (MIT's "
                      "controller keeps its state in globals, which a second run would inherit); start "
                      "each run in a process of its own (the CLI, a sweep), or use locomotion.backend: mit_ctrl");
  }
}

// Makes the bridge to MIT's controller, given the hook its compensators sit behind.
using BridgeFactory = std::function<std::unique_ptr<mmc_cs::Bridge>(mmc_cs::LegForceHook*)>;

std::string OrDefault(const std::string& file, const char* name) {
  return file.empty() ? std::string(MMC_CHEETAH_CONFIG_DIR "/") + name : file;
}

class MitLocomotion final : public control::Controller {
 public:
  // `external`: the compensators run in the controller's own process, which reports
  // their forces.
  MitLocomotion(const model::RobotDescription& robot, const MitSchedule& schedule,
                const control::LocomotionParams& loco, const SensorData* sensors, const RobotState* truth,
                control::CompensatorStack stack, double physics_dt_s, const std::string& source,
                const BridgeFactory& make_bridge, const std::string& section, bool external)
      : robot_(robot),
        schedule_(schedule),
        command_(loco.command),
        sensors_(sensors),
        truth_(truth),
        stack_(std::move(stack)),
        body_(control::BodyModelFor(robot, loco.friction_mu)),
        hook_(&stack_, &body_, kSameLegs),
        tick_rate_("mit controller_dt", kMitTickS, physics_dt_s),
        sign_(JointSigns(robot)),
        external_(external) {
    bridge_ = make_bridge(&hook_);
    // the trot's period (the scenario's gait_period_s) and the compensators' tick assume it
    if (std::abs(bridge_->dt_s() - kMitTickS) > 1e-9) {
      throw ConfigError(source + ": field '" + section + ".robot_parameters': controller_dt is " +
                        FormatNumber(bridge_->dt_s()) + "; allowed: " + FormatNumber(kMitTickS) +
                        " (the Mini Cheetah's)");
    }
  }

  void Reset(const RobotState& s) override {
    estimate_ = s;
    for (auto& f : flags_) f = 0;
  }

  Vec12 Update(const Tick& now, const RobotState&) override {
    if (now.Due(tick_rate_)) ControllerTick(now.time_s);
    Vec12 tau = Vec12::Zero();
    for (int i = 0; i < 12; ++i) {
      if (!flags_[i / 3]) continue;
      const double q = sign_[i] * sensors_->q[i], qd = sign_[i] * sensors_->qd[i];
      const double tau_mit = kp_[i] * (q_des_[i] - q) + kd_[i] * (qd_des_[i] - qd) + tau_ff_[i];
      tau[i] = sign_[i] * tau_mit;
    }
    return tau;
  }

  const RobotState* OwnEstimate() const override { return &estimate_; }
  const control::CompensatorStack* compensators() const override { return &stack_; }
  const LegVectors* ExternalCompensation_B() const override { return external_ ? &external_f_B_ : nullptr; }
  std::unique_ptr<control::Controller> Clone() const override { throw ConfigError(kNoCheckpoint); }
  void SaveState(StateWriter&) const override { throw ConfigError(kNoCheckpoint); }
  void RestoreState(StateReader&) override { throw ConfigError(kNoCheckpoint); }

 private:
  void ControllerTick(double t_s) {
    const SensorData& s = *sensors_;
    mmc_cs::BridgeInput in;
    for (int i = 0; i < 12; ++i) {
      in.q[i] = static_cast<float>(sign_[i] * s.q[i]);
      in.qd[i] = static_cast<float>(sign_[i] * s.qd[i]);
    }
    in.quat_xyzw[0] = static_cast<float>(s.q_WB.x());
    in.quat_xyzw[1] = static_cast<float>(s.q_WB.y());
    in.quat_xyzw[2] = static_cast<float>(s.q_WB.z());
    in.quat_xyzw[3] = static_cast<float>(s.q_WB.w());
    const RobotState& truth = *truth_;
    for (int i = 0; i < 3; ++i) {
      in.gyro_B[i] = static_cast<float>(s.gyro_B[i]);
      in.accel_B[i] = static_cast<float>(s.accel_B[i]);
      in.p_W[i] = static_cast<float>(truth.p_WB[i]);
      in.v_B[i] = static_cast<float>(truth.v_B[i]);
      in.w_B[i] = static_cast<float>(truth.w_B[i]);
    }
    const Vec3 v = command_.At(t_s);
    for (int i = 0; i < 3; ++i) in.v_cmd[i] = static_cast<float>(v[i]);
    in.control_mode = schedule_.ControlMode(t_s);
    in.map_off = schedule_.MapOff(t_s);
    mmc_cs::BridgeCommand out;
    bridge_->Step(in, &out);
    for (int m = 0; m < 12; ++m) {
      q_des_[m] = out.q_des[m];
      qd_des_[m] = out.qd_des[m];
      kp_[m] = out.kp[m];
      kd_[m] = out.kd[m];
      tau_ff_[m] = out.tau_ff[m];
    }
    for (int k = 0; k < kNumLegs; ++k) flags_[k] = out.flags[k];
    Publish(t_s);
  }

  void Publish(double t_s) {
    const mmc_cs::BridgeEstimate& e = bridge_->estimate();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      external_f_B_[leg] = Eigen::Map<const Eigen::Vector3d>(e.f_B[leg]);
    }
    RobotState& s = estimate_;
    if (!e.running) {  // MIT's start-up: no estimate yet
      s = *truth_;
      s.time_s = t_s;
      return;
    }
    s.time_s = t_s;
    using Vec3f = Eigen::Map<const Eigen::Vector3f>;
    SetBodyState(Vec3f(e.p_W).cast<double>(), Vec3f(e.v_W).cast<double>(),
                 Eigen::Map<const Eigen::Matrix<float, 3, 3, Eigen::RowMajor>>(&e.R_WB[0][0]).cast<double>(),
                 Vec3f(e.w_B).cast<double>(), &s);
    s.q = sensors_->q;
    s.qd = sensors_->qd;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      s.p_WF[leg] = s.p_WB + s.R_WB * robot_.legs[leg].FootPosition(s.q.segment<3>(3 * leg));
      s.contact[leg] = e.contact[leg] > 0.f;
    }
  }

  const model::RobotDescription& robot_;
  MitSchedule schedule_;
  control::VelocityCommand command_;
  const SensorData* sensors_;
  const RobotState* truth_;
  control::CompensatorStack stack_;
  control::BodyModel body_;
  StackHook hook_;
  std::unique_ptr<mmc_cs::Bridge> bridge_;
  Rate tick_rate_;
  Vec12 sign_;                           // q_mit = sign q, per joint in our order
  std::array<float, 12> q_des_{}, qd_des_{}, kp_{}, kd_{}, tau_ff_{};  // MIT's order
  std::array<int, kNumLegs> flags_{};
  RobotState estimate_;
  bool external_;
  LegVectors external_f_B_ = ZeroLegVectors();
};

}  // namespace

std::unique_ptr<control::Controller> MakeMitLocomotion(const model::RobotDescription& robot,
                                                       const MitParams& p,
                                                       const control::LocomotionParams& loco,
                                                       bool cheater_mode, const SensorData* sensors,
                                                       const RobotState* truth,
                                                       control::CompensatorStack stack,
                                                       double physics_dt_s, const std::string& source) {
  ClaimProcess(source);
  const BridgeFactory make = [&](mmc_cs::LegForceHook* hook) {
    mmc_cs::BridgeConfig c;
    c.robot_parameters = OrDefault(p.robot_parameters, "mini-cheetah-defaults.yaml");
    c.user_parameters = OrDefault(p.user_parameters, "mc-mit-ctrl-user-parameters.yaml");
    c.mmc_parameters = OrDefault(p.mmc_parameters, "mmc-ctrl-parameters.yaml");
    c.cheater_mode = cheater_mode;
    c.quiet = p.quiet;
    try {
      return mmc_cs::MakeBridge(c, hook);
    } catch (const std::runtime_error& e) {
      throw ConfigError(source + ": field 'mit': " + e.what());
    }
  };
  return std::make_unique<MitLocomotion>(robot, p.schedule, loco, sensors, truth, std::move(stack), physics_dt_s,
                                         source, make, "mit", false);
}

std::unique_ptr<control::Controller> MakeMitCtrlLocomotion(const model::RobotDescription& robot,
                                                           const MitCtrlParams& p,
                                                           const control::LocomotionParams& loco,
                                                           bool cheater_mode, const SensorData* sensors,
                                                           const RobotState* truth,
                                                           control::CompensatorStack stack,
                                                           double physics_dt_s, const std::string& source) {
  const BridgeFactory make = [&](mmc_cs::LegForceHook*) {
    mmc_cs::HostConfig c;
    c.robot_parameters = OrDefault(p.robot_parameters, "mini-cheetah-defaults.yaml");
    c.user_parameters = OrDefault(p.user_parameters, "mc-mit-ctrl-user-parameters.yaml");
    c.cheater_mode = cheater_mode;
    c.connect_timeout_s = p.connect_timeout_s;
    try {
      return mmc_cs::MakeHost(c);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(source + ": field 'mit_ctrl': " + e.what());
    }
  };
  return std::make_unique<MitLocomotion>(robot, p.schedule, loco, sensors, truth, std::move(stack), physics_dt_s,
                                         source, make, "mit_ctrl", true);
}

}  // namespace mmc::mit
