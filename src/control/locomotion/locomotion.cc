#include "control/locomotion/locomotion.h"

#include <algorithm>

namespace mmc::control {
namespace {

Gait MakeGait(const LocomotionParams& p) {
  Gait g = NamedGait(p.gait);
  g.period_s = p.gait_period_s;
  if (p.gait != GaitType::kStand) g.duty.fill(p.gait_duty);
  return g;
}

Vec3 ToVec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

}  // namespace

Vec3 VelocityCommand::At(double t_s) const {
  double scale = t_s < start_s ? 0.0 : 1.0;
  if (ramp_s > 0.0) scale = std::clamp((t_s - start_s) / ramp_s, 0.0, 1.0);
  return scale * Vec3(vx_mps, vy_mps, yaw_rate);
}

BodyModel BodyModelFor(const model::RobotDescription& robot, double mu) {
  BodyModel b;
  b.mass_kg = robot.mpc_mass_kg;
  b.inertia_B = robot.mpc_inertia_B;
  b.com_B = robot.com_stand_B;
  b.height_m = robot.body_height_m;
  b.mu = mu;
  return b;
}

CompensationLimits CompensationLimitsFor(const model::RobotDescription& robot) {
  return {robot.compensation_max_force_n, robot.compensation_max_force_rate_n_per_s};
}

LocomotionController::LocomotionController(const mjModel* nominal,
                                           const model::RobotDescription& robot,
                                           const LocomotionParams& params, const BodyModel& body,
                                           CompensatorStack compensators, double physics_dt_s)
    : params_(params),
      control_rate_("locomotion.wbic.period_s", params.wbic.period_s, physics_dt_s),
      mpc_rate_("locomotion.mpc.period_s", params.mpc.period_s, physics_dt_s),
      gait_(MakeGait(params)),
      mpc_(params.mpc, body),
      swing_(params.swing, robot),
      leg_(robot),
      compensators_(std::move(compensators)) {
  CheckParams(params_, "locomotion");
  ground_.set_foot_radius(robot.foot_radius_m);
  if (params_.mode == LocomotionMode::kWbic) wbic_.emplace(nominal, robot, params_.wbic, params_.friction_mu);
}

void LocomotionController::Reset(const RobotState& s) {
  gait_.SetGait(MakeGait(params_), s.time_s);
  gait_phase_ = gait_.PhaseAt(s.time_s);
  mpc_.Reset(s);
  swing_.Reset(s);
  ground_.Reset(s);
  v_cmd_.setZero();
  mpc_cmd_ = MpcCommand{};
  leg_cmd_ = LegCommands{};
  compensators_.Reset(s);
  mpc_failures_ = wbic_failures_ = 0;
}

Vec12 LocomotionController::Update(const Tick& now, const RobotState& s) {
  const double t = now.time_s;
  // gait phase and the filtered command; stance feet in contact show where the ground is
  if (now.Due(control_rate_)) {
    gait_phase_ = gait_.PhaseAt(t);
    v_cmd_ = (1.0 - params_.command_filter) * v_cmd_ + params_.command_filter * params_.command.At(t);
    std::array<bool, kNumLegs> standing;
    for (int leg = 0; leg < kNumLegs; ++leg) standing[leg] = gait_phase_.stance(leg) && s.contact[leg];
    ground_.Observe(standing, s.p_WF);
  }
  // convex MPC: the stance forces, with the compensators' reference offsets
  if (now.Due(mpc_rate_)) {
    ContactPlan plan;
    gait_.ContactSchedule<kMaxHorizon>(t, params_.mpc.period_s, params_.mpc.horizon, &plan);
    MpcCommand& cmd = mpc_cmd_;
    cmd.v_des = Vec3(v_cmd_.x(), v_cmd_.y(), 0.0);
    cmd.yaw_rate = v_cmd_.z();
    cmd.ground_z_m = ground_.Height(s.p_WB.x(), s.p_WB.y());
    const CompensatorOutput& compensation = compensators_.applied();
    cmd.rpy_ref = compensation.rpy_ref_offset;
    cmd.dw_dt_W = compensation.dw_dt_W;
    cmd.dv_dt_W = compensation.dv_dt_W;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      cmd.foothold_W[leg] = gait_phase_.stance(leg) ? s.p_WF[leg] : swing_.footstep(leg);
    }
    cmd.gait_period_s = params_.gait_period_s;
    if (!mpc_.Update(s, plan, cmd)) ++mpc_failures_;
  }
  // swing-foot targets, then the whole-body controller's leg commands
  if (now.Due(control_rate_)) {
    const Mat3 Rz = Eigen::AngleAxisd(s.rpy.z(), Vec3::UnitZ()).toRotationMatrix();
    swing_.Update(s, gait_phase_, Rz * Vec3(v_cmd_.x(), v_cmd_.y(), 0.0), v_cmd_.z(), ground_);
    if (wbic_) {
      WholeBodyCommands(s);
    } else {
      MpcOnlyCommands(s);
    }
  }
  // compensators, each at its own rate, summed and limited by the safety stage
  CompensatorContext context;
  context.stance = gait_phase_.Stance();
  context.cycle_phase = gait_phase_.CyclePhase();
  context.gait_period_s = params_.gait_period_s;
  context.v_cmd = v_cmd_;
  context.body = &mpc_.body();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!context.stance[leg]) continue;
    context.f_W[leg] = (wbic_ ? wbic_out_.f_W[leg] : mpc_.forces()[leg]) -
                       s.R_WB * compensators_.applied().f_B[leg];
  }
  const CompensatorOutput& compensation = compensators_.Update(now, s, context);
  // leg controller: PD, feed-forward and the compensators' forces on stance legs
  return leg_.Torques(s, leg_cmd_, compensation.f_B, context.stance);
}

std::string LocomotionController::NonFiniteStage() const {
  const auto finite = [](const LegVectors& v) {
    return std::all_of(v.begin(), v.end(), [](const Vec3& x) { return x.allFinite(); });
  };
  if (!finite(mpc_.forces())) return "mpc";
  if (wbic_ && !(wbic_out_.tau_ff.allFinite() && wbic_out_.q_des.allFinite() &&
                 wbic_out_.qd_des.allFinite() && finite(wbic_out_.f_W))) {
    return "wbic";
  }
  return compensators_.NonFinite();
}

void LocomotionController::WholeBodyCommands(const RobotState& s) {
  const auto& ref = mpc_.reference(0);
  WbicCommand c;
  c.rpy_des = ref.segment<3>(0);
  c.p_des_W = ref.segment<3>(3) - s.R_WB * mpc_.com_offset_B();
  c.w_des_W = ref.segment<3>(6);
  c.v_des_W = ref.segment<3>(9);
  c.stance = gait_phase_.Stance();
  c.f_mpc_W = mpc_.forces();
  for (int leg = 0; leg < kNumLegs; ++leg) c.swing[leg] = swing_.target(leg);
  wbic_->Update(s, c, &wbic_out_);
  if (!wbic_out_.qp_ok) ++wbic_failures_;
  const LegGains& g = params_.leg;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegCommand& lc = leg_cmd_[leg];
    lc = LegCommand{};
    lc.q_des = wbic_out_.q_des.segment<3>(3 * leg);
    lc.qd_des = wbic_out_.qd_des.segment<3>(3 * leg);
    lc.tau_ff = wbic_out_.tau_ff.segment<3>(3 * leg);
    lc.kp_joint = ToVec(g.kp_joint);
    lc.kd_joint = ToVec(g.kd_joint);
    if (c.stance[leg]) StanceDamping(s, leg, &lc);
  }
}

void LocomotionController::MpcOnlyCommands(const RobotState& s) {
  // forces through J^T on stance legs, Cartesian PD on swing legs, all in B
  const LegGains& g = params_.leg;
  const Mat3 R_BW = s.R_WB.transpose();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegCommand& lc = leg_cmd_[leg];
    lc = LegCommand{};
    if (gait_phase_.stance(leg)) {
      lc.f_ff_B = -R_BW * mpc_.forces()[leg];
      StanceDamping(s, leg, &lc);
    } else {
      const FootTarget& t = swing_.target(leg);
      lc.p_des_B = R_BW * (t.p - s.p_WB);
      lc.v_des_B = R_BW * (t.v - s.v_WB);
      lc.kp_cart = ToVec(g.kp_swing_cartesian);
      lc.kd_cart.setConstant(g.kd_swing_cartesian);
    }
  }
}

void LocomotionController::StanceDamping(const RobotState& s, int leg, LegCommand* lc) const {
  lc->kd_cart.setConstant(params_.leg.kd_stance_cartesian);
  if (params_.leg.stance_damping == StanceDamping::kZero) return;
  // a foot that stays put while the body moves with the MPC's reference twist
  const auto& ref = mpc_.reference(0);
  const Vec3 w_W = ref.segment<3>(6), v_W = ref.segment<3>(9);
  lc->v_des_B = -s.R_WB.transpose() * (v_W + w_W.cross(s.p_WF[leg] - s.p_WB));
}

}  // namespace mmc::control
