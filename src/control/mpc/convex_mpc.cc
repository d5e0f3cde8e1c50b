#include "control/mpc/convex_mpc.h"

#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "common/rotation.h"
#include "qp/friction.h"

namespace mmc::control {
namespace {

double WrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

ConvexMpc::ConvexMpc(const MpcParams& params, const MpcBody& body) : params_(params), body_(body) {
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

void ConvexMpc::Discretise(const RobotState& s, const Vec3& p_com) {
  const Mat3 Rz = Eigen::AngleAxisd(s.rpy.z(), Vec3::UnitZ()).toRotationMatrix();
  const Mat3 I_W = Rz * body_.inertia_B.asDiagonal() * Rz.transpose();
  const Mat3 I_W_inv = I_W.inverse();
  Eigen::Matrix<double, 25, 25> M = Eigen::Matrix<double, 25, 25>::Zero();
  M.block<3, 3>(0, 6) = Rz.transpose();
  M.block<3, 3>(3, 9) = Mat3::Identity();
  M(11, 12) = 1.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 r = s.p_WF[leg] - p_com;
    M.block<3, 3>(6, 13 + 3 * leg) = I_W_inv * Skew(r);
    M.block<3, 3>(9, 13 + 3 * leg) = Mat3::Identity() / body_.mass_kg;
  }
  const Eigen::Matrix<double, 25, 25> E = (M * params_.period_s).exp();
  Ad_ = E.block<13, 13>(0, 0);
  Bd_ = E.block<13, 12>(0, 13);
}

bool ConvexMpc::Update(const RobotState& s, const ContactPlan& contact, const MpcCommand& cmd) {
  const int n = params_.horizon;
  const double dt = params_.period_s;
  const Vec3 p_com = s.p_WB + s.R_WB * body_.com_B;
  Discretise(s, p_com);

  // reference: integrate the command from a start that stays near the body
  const Mat3 Rz = Eigen::AngleAxisd(s.rpy.z(), Vec3::UnitZ()).toRotationMatrix();
  const Vec3 v_des_W = Rz * cmd.v_des;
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
        Bqp_.block<13, 3>(13 * i, c).noalias() = Apow_[i - k] * Bd_.middleCols<3>(3 * leg);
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
