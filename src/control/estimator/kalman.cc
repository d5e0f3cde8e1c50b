#include "control/estimator/kalman.h"

#include <Eigen/Cholesky>

#include "common/rotation.h"

namespace mmc::control {

KalmanEstimator::KalmanEstimator(const KalmanParams& params, const model::RobotDescription& robot)
    : params_(params), robot_(&robot) {
  CheckParams(params_, "kalman");
}

void KalmanEstimator::Reset(const RobotState& s) {
  x_.setZero();
  x_.segment<3>(0) = s.p_WB;
  x_.segment<3>(3) = s.v_WB;
  ground_z_ = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    x_.segment<3>(6 + 3 * leg) = s.p_WF[leg];
    ground_z_ += s.p_WF[leg].z() / kNumLegs;
  }
  P_ = Eigen::Matrix<double, 18, 18>::Identity() * 1e-4;
}

void KalmanEstimator::Update(const SensorData& m, const std::array<bool, kNumLegs>& stance,
                             double dt, RobotState* out) {
  const Mat3 R = m.q_WB.toRotationMatrix();
  // predict
  Eigen::Matrix<double, 18, 18> A = Eigen::Matrix<double, 18, 18>::Identity();
  A.block<3, 3>(0, 3) = Mat3::Identity() * dt;
  const Vec3 a_W = R * m.accel_B + Vec3(0.0, 0.0, -kGravity);
  x_ = A * x_;
  x_.segment<3>(3) += a_W * dt;
  // a foot is trusted when it is scheduled in stance and senses the ground
  std::array<bool, kNumLegs> trusted;
  for (int leg = 0; leg < kNumLegs; ++leg) trusted[leg] = stance[leg] && m.contact[leg];
  Eigen::Matrix<double, 18, 1> q;
  q.segment<3>(0).setConstant(params_.sigma_position * params_.sigma_position * dt);
  q.segment<3>(3).setConstant(params_.sigma_acceleration * params_.sigma_acceleration * dt);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double f = trusted[leg] ? 1.0 : params_.swing_factor;
    q.segment<3>(6 + 3 * leg).setConstant(std::pow(f * params_.sigma_foot, 2) * dt);
  }
  P_ = A * P_ * A.transpose();
  P_.diagonal() += q;

  // measure
  Eigen::Matrix<double, 28, 18> C = Eigen::Matrix<double, 28, 18>::Zero();
  Eigen::Matrix<double, 28, 1> y, r;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 ql = m.q.segment<3>(3 * leg), qdl = m.qd.segment<3>(3 * leg);
    Vec3& p_BF = p_BF_[leg];
    Mat3 J;
    robot_->legs[leg].FootPositionAndJacobian(ql, &p_BF, &J);
    const Vec3 v_rel = m.gyro_B.cross(p_BF) + J * qdl;
    const double f = trusted[leg] ? 1.0 : params_.swing_factor;
    C.block<3, 3>(3 * leg, 0) = -Mat3::Identity();
    C.block<3, 3>(3 * leg, 6 + 3 * leg) = Mat3::Identity();
    y.segment<3>(3 * leg) = R * p_BF;
    r.segment<3>(3 * leg).setConstant(std::pow(f * params_.sigma_kinematics, 2));
    C.block<3, 3>(12 + 3 * leg, 3) = Mat3::Identity();
    y.segment<3>(12 + 3 * leg) = -R * v_rel;
    r.segment<3>(12 + 3 * leg).setConstant(std::pow(f * params_.sigma_velocity, 2));
    C(24 + leg, 6 + 3 * leg + 2) = 1.0;
    y[24 + leg] = ground_z_;
    r[24 + leg] = std::pow(f * params_.sigma_height, 2);
  }
  Eigen::Matrix<double, 28, 28> S = C * P_ * C.transpose();
  S.diagonal() += r;
  const Eigen::Matrix<double, 18, 28> K = (S.ldlt().solve(C * P_)).transpose();
  x_ += K * (y - C * x_);
  P_ = (Eigen::Matrix<double, 18, 18>::Identity() - K * C) * P_;
  P_ = 0.5 * (P_ + P_.transpose());

  // the estimated state
  out->time_s = m.time_s;
  out->p_WB = x_.segment<3>(0);
  out->v_WB = x_.segment<3>(3);
  out->q_WB = m.q_WB;
  out->R_WB = R;
  out->rpy = RpyFromRotation(R);
  out->w_B = m.gyro_B;
  out->w_WB = R * m.gyro_B;
  out->v_B = R.transpose() * out->v_WB;
  out->q = m.q;
  out->qd = m.qd;
  out->tau = m.tau;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    out->p_WF[leg] = out->p_WB + R * p_BF_[leg];
    out->contact[leg] = m.contact[leg];
  }
}

}  // namespace mmc::control
