#include "control/wbc/wbic.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "common/rotation.h"
#include "qp/friction.h"

namespace mmc::control {
namespace {

using RowJac = Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>>;

}  // namespace

Wbic::Wbic(const mjModel* nominal, const model::RobotDescription& robot, const WbicParams& params,
           double mu)
    : model_(nominal),
      data_(nominal),
      index_(&robot.index),
      params_(params),
      mu_(mu),
      nv_(nominal->nv) {
  CheckParams(params_, "wbic");
  M_.resize(nv_, nv_);
  h_.resize(nv_);
  jacp_.resize(3 * nv_);
  jacr_.resize(3 * nv_);
  for (auto& J : J_foot_) J.resize(3, nv_);
  J_body_pos_.resize(3, nv_);
  J_body_ori_.resize(3, nv_);
}

Wbic::MatX Wbic::SymPinv(const MatX& A) const {
  // eigen-decomposition with small eigenvalues dropped: robust near singular legs
  Eigen::SelfAdjointEigenSolver<MatX> eig(A);
  const VecX& l = eig.eigenvalues();
  const double tol = 1e-9 * std::max(1.0, l.cwiseAbs().maxCoeff());
  VecX inv = VecX::Zero(l.size());
  for (int i = 0; i < l.size(); ++i) {
    if (l[i] > tol) inv[i] = 1.0 / l[i];
  }
  return eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
}

void Wbic::Evaluate(const RobotState& s) {
  mjData* d = data_.get();
  double* qpos = d->qpos + index_->root_qpos;
  double* qvel = d->qvel + index_->root_dof;
  for (int k = 0; k < 3; ++k) qpos[k] = s.p_WB[k], qvel[k] = s.v_WB[k], qvel[3 + k] = s.w_B[k];
  qpos[3] = s.q_WB.w(), qpos[4] = s.q_WB.x(), qpos[5] = s.q_WB.y(), qpos[6] = s.q_WB.z();
  for (int k = 0; k < kNumJoints; ++k) {
    d->qpos[index_->qpos_adr[k]] = s.q[k];
    d->qvel[index_->dof_adr[k]] = s.qd[k];
  }
  // the pieces of mj_forward the dynamics need: no collision, no constraint
  mj_kinematics(model_, d);
  mj_comPos(model_, d);
  mj_crb(model_, d);
  mj_comVel(model_, d);
  mj_fullM(model_, M_.data(), d->qM);  // symmetric: row- or column-major alike
  mj_rne(model_, d, 0, h_.data());
  Minv_ = M_.llt().solve(MatX::Identity(nv_, nv_));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    mj_jacSite(model_, d, jacp_.data(), nullptr, index_->foot_site[leg]);
    J_foot_[leg] = RowJac(jacp_.data(), 3, nv_);
  }
  mj_jacBody(model_, d, jacp_.data(), jacr_.data(), index_->body_id);
  J_body_pos_ = RowJac(jacp_.data(), 3, nv_);
  J_body_ori_ = RowJac(jacr_.data(), 3, nv_);
}

void Wbic::AddTask(const MatX& J, const VecX& e, const VecX& xd_des, const VecX& xdd_cmd) {
  const MatX I = MatX::Identity(nv_, nv_);
  // kinematic pass
  const MatX Jk = J * N_kin_;
  const MatX Jk_pinv = Jk.transpose() * SymPinv(Jk * Jk.transpose());
  dq_ += Jk_pinv * (e - J * dq_);
  qd_cmd_ += Jk_pinv * (xd_des - J * qd_cmd_);
  N_kin_ = N_kin_ * (I - Jk_pinv * Jk);
  // acceleration pass, dynamically consistent
  const MatX Jd = J * N_dyn_;
  const MatX Jd_bar = Minv_ * Jd.transpose() * SymPinv(Jd * Minv_ * Jd.transpose());
  qdd_ += Jd_bar * (xdd_cmd - J * qdd_);
  N_dyn_ = N_dyn_ * (I - Jd_bar * Jd);
}

void Wbic::Update(const RobotState& s, const WbicCommand& cmd, WbicOutput* out) {
  Evaluate(s);
  const VecX qvel = Eigen::Map<const VecX>(data_->qvel, nv_);

  // contact: the first priority, whose null space the tasks live in
  int nc = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) nc += cmd.stance[leg];
  Jc_.resize(3 * nc, nv_);
  for (int leg = 0, i = 0; leg < kNumLegs; ++leg) {
    if (cmd.stance[leg]) Jc_.middleRows<3>(3 * i++) = J_foot_[leg];
  }
  const MatX I = MatX::Identity(nv_, nv_);
  dq_.setZero(nv_);
  qd_cmd_.setZero(nv_);
  qdd_.setZero(nv_);
  if (nc > 0) {
    const MatX Jc_pinv = Jc_.transpose() * SymPinv(Jc_ * Jc_.transpose());
    N_kin_ = I - Jc_pinv * Jc_;
    const MatX Jc_bar = Minv_ * Jc_.transpose() * SymPinv(Jc_ * Minv_ * Jc_.transpose());
    N_dyn_ = I - Jc_bar * Jc_;
  } else {
    N_kin_ = I;
    N_dyn_ = I;
  }

  // body orientation: the error as a rotation vector in W
  const Eigen::AngleAxisd err(RotationFromRpy(cmd.rpy_des) * s.R_WB.transpose());
  const Vec3 e_ori = err.angle() * err.axis();
  AddTask(J_body_ori_, e_ori, cmd.w_des_W,
          params_.kp_ori * e_ori + params_.kd_ori * (cmd.w_des_W - s.w_WB));
  // body position
  const Vec3 e_pos = cmd.p_des_W - s.p_WB;
  AddTask(J_body_pos_, e_pos, cmd.v_des_W,
          params_.kp_pos * e_pos + params_.kd_pos * (cmd.v_des_W - s.v_WB));
  // swing feet
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (cmd.stance[leg]) continue;
    const FootTarget& t = cmd.swing[leg];
    const Vec3 e = t.p - s.p_WF[leg];
    const Vec3 v = J_foot_[leg] * qvel;
    AddTask(J_foot_[leg], e, t.v, t.a + params_.kp_swing * e + params_.kd_swing * (t.v - v));
  }

  // QP: relax the base acceleration and the MPC forces to satisfy the base dynamics
  const int n = 6 + 3 * nc;
  qp_.Resize(n, 6 + 4 * nc);
  VecX f_mpc(3 * nc);
  for (int leg = 0, i = 0; leg < kNumLegs; ++leg) {
    if (cmd.stance[leg]) f_mpc.segment<3>(3 * i++) = cmd.f_mpc_W[leg];
  }
  for (int i = 0; i < 6; ++i) qp_.H(i, i) = 2.0 * params_.w_base;
  for (int i = 6; i < n; ++i) qp_.H(i, i) = 2.0 * params_.w_force;
  qp_.A.topLeftCorner(6, 6) = M_.topLeftCorner(6, 6);
  if (nc > 0) qp_.A.topRightCorner(6, 3 * nc) = -Jc_.leftCols(6).transpose();
  VecX rhs = -(M_.topRows(6) * qdd_ + h_.head(6));
  if (nc > 0) rhs += Jc_.leftCols(6).transpose() * f_mpc;
  qp_.lb.head(6) = rhs;
  qp_.ub.head(6) = rhs;
  for (int i = 0; i < nc; ++i) {
    const int row = 6 + 4 * i, col = 6 + 3 * i;
    qp::SetFrictionPyramid(&qp_, row, col, mu_, params_.fz_max_n);
    // the rows constrain f_mpc + d_f: move the MPC part to the bounds
    for (int r = row; r < row + 4; ++r) {
      const double a_f = qp_.A.row(r).segment<3>(col).dot(f_mpc.segment<3>(3 * i));
      qp_.lb[r] -= a_f;
      qp_.ub[r] -= a_f;
    }
    qp_.xl[col + 2] -= f_mpc[3 * i + 2];
    qp_.xu[col + 2] -= f_mpc[3 * i + 2];
  }
  out->qp_ok = solver_.Solve(qp_, &qp_result_) == qp::QpStatus::kOptimal;
  VecX delta = VecX::Zero(n);
  if (out->qp_ok) delta = qp_result_.x;

  VecX qdd = qdd_;
  qdd.head(6) += delta.head(6);
  const VecX f = f_mpc + delta.tail(3 * nc);
  VecX tau = M_ * qdd + h_;
  if (nc > 0) tau -= Jc_.transpose() * f;
  for (int k = 0; k < kNumJoints; ++k) {
    const int dof = index_->dof_adr[k];
    out->tau_ff[k] = tau[dof];
    out->q_des[k] = s.q[k] + dq_[dof];
    out->qd_des[k] = qd_cmd_[dof];
  }
  for (int leg = 0, i = 0; leg < kNumLegs; ++leg) {
    out->f_W[leg] = cmd.stance[leg] ? Vec3(f.segment<3>(3 * i++)) : Vec3::Zero();
  }
}

}  // namespace mmc::control
