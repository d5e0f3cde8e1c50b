#include "control/locomotion/locomotion.h"

#include <algorithm>

#include "model/kinematics.h"
#include "model/robot_index.h"

namespace mmc::control {
namespace {

Gait MakeGait(const LocomotionParams& p) {
  Gait g = NamedGait(p.gait);
  g.period_s = p.gait_period_s;
  if (p.gait != "stand") g.duty.fill(p.gait_duty);
  return g;
}

Vec3 ToVec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

}  // namespace

LocomotionController::LocomotionController(const mjModel* nominal, const LocomotionParams& params)
    : params_(params),
      gait_(MakeGait(params)),
      mpc_(params.mpc, model::CenterOfMassInBody(nominal, Vec3(0.0, -0.8, 1.6))),
      swing_(params.swing) {
  CheckParams(params_, "locomotion");
  // the feet are spheres: the ground lies one radius below the foot sites
  const model::RobotIndex index = model::RobotIndex::Build(nominal);
  ground_.set_foot_radius(nominal->geom_size[3 * index.foot_geom[0]]);
  if (params_.mode == "wbic") wbic_ = std::make_unique<Wbic>(nominal, params_.wbic);
}

void LocomotionController::Reset(const RobotState& s) {
  gait_.SetGait(MakeGait(params_), s.time_s);
  mpc_.Reset(s);
  swing_.Reset(s);
  ground_.Reset(s);
  stance_.fill(true);
  v_cmd_filtered_.setZero();
  v_des_W_.setZero();
  for (int leg = 0; leg < kNumLegs; ++leg) phase_[leg] = gait_.Phase(leg, s.time_s);
  mpc_failures_ = wbic_failures_ = 0;
}

Vec3 LocomotionController::CommandNow(double t_s) const {
  const VelocityCommand& c = params_.command;
  double scale = t_s < c.start_s ? 0.0 : 1.0;
  if (c.ramp_s > 0.0) scale = std::clamp((t_s - c.start_s) / c.ramp_s, 0.0, 1.0);
  return scale * Vec3(c.vx_mps, c.vy_mps, c.yaw_rate);
}

void LocomotionController::UpdateMpc(const RobotState& s) {
  ContactPlan plan;
  gait_.ContactSchedule<kMaxHorizon>(s.time_s, params_.mpc.period_s, params_.mpc.horizon, &plan);
  MpcCommand cmd;
  cmd.v_des = Vec3(v_cmd_filtered_.x(), v_cmd_filtered_.y(), 0.0);
  cmd.yaw_rate = v_cmd_filtered_.z();
  cmd.ground_z_m = ground_.Height(s.p_WB.x(), s.p_WB.y());
  if (!mpc_.Update(s, plan, cmd)) ++mpc_failures_;
}

void LocomotionController::UpdateWbic(const RobotState& s) {
  const double a = params_.command_filter;
  v_cmd_filtered_ = (1.0 - a) * v_cmd_filtered_ + a * CommandNow(s.time_s);
  const Mat3 Rz = Eigen::AngleAxisd(s.rpy.z(), Vec3::UnitZ()).toRotationMatrix();
  v_des_W_ = Rz * Vec3(v_cmd_filtered_.x(), v_cmd_filtered_.y(), 0.0);

  // gait phase; a stance foot that senses contact tells us where the ground is
  std::array<bool, kNumLegs> standing;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    phase_[leg] = gait_.Phase(leg, s.time_s);
    stance_[leg] = phase_[leg].stance;
    standing[leg] = stance_[leg] && s.contact[leg];
  }
  ground_.Observe(standing, s.p_WF);
  swing_.Update(s, phase_, v_des_W_, v_cmd_filtered_.z(), ground_);

  const LegGains& g = params_.leg;
  if (wbic_) {
    const auto& ref = mpc_.reference(0);
    WbicCommand c;
    c.rpy_des = ref.segment<3>(0);
    c.p_des_W = ref.segment<3>(3) - s.R_WB * mpc_.com_offset_B();
    c.w_des_W = ref.segment<3>(6);
    c.v_des_W = ref.segment<3>(9);
    c.stance = stance_;
    c.f_mpc_W = mpc_.forces();
    for (int leg = 0; leg < kNumLegs; ++leg) c.swing[leg] = swing_.target(leg);
    wbic_->Update(s, c, &wbic_out_);
    if (!wbic_out_.qp_ok) ++wbic_failures_;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      LegCommand& lc = leg_cmd_[leg];
      lc = LegCommand{};
      lc.q_des = wbic_out_.q_des.segment<3>(3 * leg);
      lc.qd_des = wbic_out_.qd_des.segment<3>(3 * leg);
      lc.tau_ff = wbic_out_.tau_ff.segment<3>(3 * leg);
      lc.kp_joint = ToVec(g.kp_joint);
      lc.kd_joint = ToVec(g.kd_joint);
      if (stance_[leg]) lc.kd_cart.setConstant(g.kd_stance_cartesian);
    }
    return;
  }
  // MPC only: forces through J^T on stance legs, Cartesian PD on swing legs, all in B
  const Mat3 R_BW = s.R_WB.transpose();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegCommand& lc = leg_cmd_[leg];
    lc = LegCommand{};
    if (stance_[leg]) {
      lc.f_ff_B = -R_BW * mpc_.forces()[leg];
      lc.kd_cart.setConstant(g.kd_stance_cartesian);
    } else {
      const FootTarget& t = swing_.target(leg);
      lc.p_des_B = R_BW * (t.p - s.p_WB);
      lc.v_des_B = R_BW * (t.v - s.v_WB);
      lc.kp_cart = ToVec(g.kp_swing_cartesian);
      lc.kd_cart.setConstant(g.kd_swing_cartesian);
    }
  }
}

std::array<bool, kNumLegs> LocomotionController::SettledStance() const {
  std::array<bool, kNumLegs> settled;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // a four-legged stand is settled all along
    const bool always = phase_[leg].swing_duration_s <= 0.0;
    settled[leg] = stance_[leg] && (always || (phase_[leg].phase > 0.1 && phase_[leg].phase < 0.9));
  }
  return settled;
}

Vec12 LocomotionController::LegTorque(const RobotState& s,
                                      const LegVectors& extra_f_B) const {
  LegCommands cmd = leg_cmd_;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (stance_[leg]) cmd[leg].f_ff_B += extra_f_B[leg];
  }
  return LegTorques(s, cmd);
}

}  // namespace mmc::control
