#include "control/mpc/convex_mpc.h"

#include <algorithm>
#include <cmath>

#include "common/rotation.h"
#include "qp/friction.h"

namespace mmc::control {
namespace {

double WrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

ConvexMpc::ConvexMpc(const MpcParams& params, const BodyModel& body)
    : params_(params), body_(body) {
  CheckParams(params_, "mpc");
  const int n = params_.horizon;
  s_diag_.resize(13 * n);
  err_.resize(13 * n);
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < 12; ++i) s_diag_[13 * k + i] = params_.weights[i];
    s_diag_[13 * k + 12] = 0.0;
  }
}

void ConvexMpc::Reset(const RobotState& s) {
  p_des_ = s.p_WB + s.R_WB * body_.com_B;
  yaw_des_ = s.rpy.z();
  for (auto& f : f_W_) f.setZero();
}

void ConvexMpc::Discretise(const RobotState& s, const Vec3& p_com, const ContactPlan& contact,
                           const MpcCommand& cmd, const Vec3& v_des_W) {
  const double dt = params_.period_s;
  const Mat3 Rz = Eigen::AngleAxisd(s.rpy.z(), Vec3::UnitZ()).toRotationMatrix();
  const Mat3 I_W_inv = (Rz * body_.inertia_B.asDiagonal() * Rz.transpose()).inverse();
  Ad_.setIdentity();
  Ad_.block<3, 3>(0, 6) = Rz.transpose() * dt;
  Ad_.block<3, 3>(3, 9) = Mat3::Identity() * dt;
  // the constant state is -g: a column entry c gives the acceleration -g c
  const Vec3 dv_W = cmd.dv_dt_W + Vec3(0.0, 0.0, -kGravity);
  const Vec3 c_w = cmd.dw_dt_W / -kGravity, c_v = dv_W / -kGravity;
  Ad_.block<3, 1>(6, 12) = c_w * dt;
  Ad_.block<3, 1>(9, 12) = c_v * dt;
  Ad_.block<3, 1>(0, 12) = Rz.transpose() * c_w * (0.5 * dt * dt);
  Ad_.block<3, 1>(3, 12) = c_v * (0.5 * dt * dt);
  const bool predicted = params_.lever_arms == LeverArms::kPredicted;
  LegVectors p_F = predicted ? cmd.foothold_W : s.p_WF;
  // a foot in the air at step 0 first lands on its footstep; every other touchdown in the
  // horizon lands a stride beyond the foot's last foothold
  std::array<bool, kNumLegs> on_footstep_next{};
  for (int leg = 0; leg < kNumLegs; ++leg) on_footstep_next[leg] = !contact[0][leg];
  const Vec3 stride_W = v_des_W * cmd.gait_period_s;
  for (int k = 0; k < params_.horizon; ++k) {
    Vec3 p_k = p_com;
    if (predicted) p_k += v_des_W * ((k + 0.5) * dt);
    auto& Bd = Bd_[k];
    Bd.setZero();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (predicted && k > 0 && contact[k][leg] && !contact[k - 1][leg]) {
        if (on_footstep_next[leg]) {
          on_footstep_next[leg] = false;
        } else {
          p_F[leg] += stride_W;
        }
      }
      const Mat3 dw = I_W_inv * Skew(p_F[leg] - p_k) * dt;  // rotational velocity per N
      Bd.block<3, 3>(6, 3 * leg) = dw;
      Bd.block<3, 3>(0, 3 * leg) = 0.5 * dt * Rz.transpose() * dw;
      Bd.block<3, 3>(9, 3 * leg) = Mat3::Identity() * (dt / body_.mass_kg);
      Bd.block<3, 3>(3, 3 * leg) = Mat3::Identity() * (0.5 * dt * dt / body_.mass_kg);
    }
  }
}

bool ConvexMpc::Update(const RobotState& s, const ContactPlan& contact, const MpcCommand& cmd) {
  const int n = params_.horizon;
  const double dt = params_.period_s;
  const Vec3 p_com = s.p_WB + s.R_WB * body_.com_B;
  const Mat3 Rz = Eigen::AngleAxisd(s.rpy.z(), Vec3::UnitZ()).toRotationMatrix();
  const Vec3 v_des_W = Rz * cmd.v_des;
  Discretise(s, p_com, contact, cmd, v_des_W);

  // reference: integrate the command from a start that stays near the body
  yaw_des_ = s.rpy.z() + WrapAngle(yaw_des_ + cmd.yaw_rate * dt - s.rpy.z());
  p_des_ += v_des_W * dt;
  for (int k = 0; k < 2; ++k) {
    p_des_[k] = std::clamp(p_des_[k], p_com[k] - params_.max_lead_m, p_com[k] + params_.max_lead_m);
  }
  const double pitch_ref = cmd.rpy_ref.y(), roll_ref = cmd.rpy_ref.x();
  for (int k = 0; k < n; ++k) {
    auto& x = x_ref_[k];
    const double tk = (k + 1) * dt;
    x << roll_ref, pitch_ref, yaw_des_ + cmd.yaw_rate * tk, p_des_ + v_des_W * tk, 0, 0,
        cmd.yaw_rate, v_des_W, -kGravity;
    x[5] = cmd.ground_z_m + body_.height_m + body_.com_B.z();  // the body origin at height_m
    x[11] = 0.0;
  }

  // variables: the forces of stance feet only
  int nvar = 0;
  for (int k = 0; k < n; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      column_[k * kNumLegs + leg] = contact[k][leg] ? nvar : -1;
      if (contact[k][leg]) nvar += 3;
    }
  }
  for (auto& f : f_W_) f.setZero();
  if (nvar == 0) return true;

  // powers of A, and B_qp block (i, k) = A^(i-k) B_k for k <= i
  Apow_[0].setIdentity();
  for (int k = 1; k <= n; ++k) Apow_[k].noalias() = Ad_ * Apow_[k - 1];
  if (Bqp_.rows() != 13 * n || Bqp_.cols() != nvar) Bqp_.resize(13 * n, nvar);
  Bqp_.setZero();
  for (int k = 0; k < n; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int c = column_[k * kNumLegs + leg];
      if (c < 0) continue;
      for (int i = k; i < n; ++i) {
        Bqp_.block<13, 3>(13 * i, c).noalias() = Apow_[i - k] * Bd_[k].middleCols<3>(3 * leg);
      }
    }
  }
  Eigen::Matrix<double, 13, 1> x0;
  x0 << s.rpy, p_com, s.w_WB, s.v_WB, -kGravity;
  for (int i = 0; i < n; ++i) err_.segment<13>(13 * i) = Apow_[i + 1] * x0 - x_ref_[i];

  qp_.Resize(nvar, 4 * (nvar / 3));
  qp_.H.noalias() = 2.0 * Bqp_.transpose() * s_diag_.asDiagonal() * Bqp_;
  qp_.H.diagonal().array() += 2.0 * params_.alpha;
  qp_.g.noalias() = 2.0 * Bqp_.transpose() * (s_diag_.asDiagonal() * err_);
  for (int v = 0; v < nvar / 3; ++v) {
    qp::SetFrictionPyramid(&qp_, 4 * v, 3 * v, body_.mu, params_.f_max_n);
  }
  if (solver_.Solve(qp_, &result_) != qp::QpStatus::kOptimal) return false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int c = column_[leg];
    if (c >= 0) f_W_[leg] = result_.x.segment<3>(c);
  }
  return true;
}

}  // namespace mmc::control
