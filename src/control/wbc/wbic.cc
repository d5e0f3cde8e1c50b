#include "control/wbc/wbic.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "common/rotation.h"
#include "qp/friction.h"

namespace mmc::control {
namespace {

// The inverse of a symmetric positive definite matrix by its Cholesky factor, A = L L^T,
// A^-1 = L^-T L^-1, in plain loops (the matrices are at most 18 x 18, where Eigen's
// blocked solvers cost more than they save). False, and *inv untouched, unless every
// pivot is above min_ratio of the largest.
template <class M>
bool InvertSpd(const M& A, double min_ratio, M* inv) {
  const int n = static_cast<int>(A.rows());
  M L = M::Zero(n, n);
  double dmin = std::numeric_limits<double>::infinity(), dmax = 0.0;
  for (int j = 0; j < n; ++j) {
    double d = A(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > 0.0)) return false;
    L(j, j) = std::sqrt(d);
    dmin = std::min(dmin, L(j, j));
    dmax = std::max(dmax, L(j, j));
    for (int i = j + 1; i < n; ++i) {
      double v = A(i, j);
      for (int k = 0; k < j; ++k) v -= L(i, k) * L(j, k);
      L(i, j) = v / L(j, j);
    }
  }
  if (dmin <= min_ratio * dmax) return false;
  M Linv = M::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    Linv(j, j) = 1.0 / L(j, j);
    for (int i = j + 1; i < n; ++i) {
      double sum = 0.0;
      for (int k = j; k < i; ++k) sum += L(i, k) * Linv(k, j);
      Linv(i, j) = -sum / L(i, i);
    }
  }
  *inv = Linv.transpose().lazyProduct(Linv);
  return true;
}

// The pseudo-inverse of a symmetric PSD matrix: the inverse when it is well conditioned
// (every stance leg away from its singularity), else by its eigen-decomposition with the
// eigenvalues below 1e-9 of the largest dropped. Fixed (or fixed-maximum) sizes, so
// nothing is allocated.
template <class M>
M SymPinv(const M& A) {
  M inv;
  if (InvertSpd(A, 1e-3, &inv)) return inv;
  Eigen::SelfAdjointEigenSolver<M> eig(A);
  const auto& l = eig.eigenvalues();
  const double tol = 1e-9 * std::max(1.0, l.cwiseAbs().maxCoeff());
  auto inv_l = l;
  for (int i = 0; i < l.size(); ++i) inv_l[i] = l[i] > tol ? 1.0 / l[i] : 0.0;
  const M V = eig.eigenvectors();
  return (V * inv_l.asDiagonal()).lazyProduct(V.transpose());
}

}  // namespace

Wbic::Wbic(const mjModel* nominal, const model::RobotDescription& robot, const WbicParams& params,
           double mu)
    : model_(nominal), index_(&robot.index), params_(params), mu_(mu), data_(nominal) {
  CheckParams(params_, "wbic");
  jacp_.resize(3, kNv);
  jacr_.resize(3, kNv);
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
  // M^-1 once per tick; M is positive definite (armature on every joint)
  InvertSpd(M_, 0.0, &Minv_);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    mj_jacSite(model_, d, jacp_.data(), nullptr, index_->foot_site[leg]);
    J_foot_[leg] = jacp_;
  }
  mj_jacBody(model_, d, jacp_.data(), jacr_.data(), index_->body_id);
  J_body_pos_ = jacp_;
  J_body_ori_ = jacr_;
}

void Wbic::AddTask(const Jac3& J, const Vec3& e, const Vec3& xd_des, const Vec3& xdd_cmd) {
  // kinematic pass: N <- N (I - Jk^+ Jk) = N - (N Jk^+) Jk
  const Jac3 Jk = J.lazyProduct(N_kin_);
  const Eigen::Matrix<double, kNv, 3> Jk_pinv = Jk.transpose().lazyProduct(SymPinv<Mat3>(Jk.lazyProduct(Jk.transpose())));
  dq_ += Jk_pinv * (e - J * dq_);
  qd_cmd_ += Jk_pinv * (xd_des - J * qd_cmd_);
  const Eigen::Matrix<double, kNv, 3> NJk_pinv = N_kin_.lazyProduct(Jk_pinv);
  N_kin_ -= NJk_pinv.lazyProduct(Jk);
  // acceleration pass, dynamically consistent: J_bar = M^-1 Jd^T (Jd M^-1 Jd^T)^+
  const Jac3 Jd = J.lazyProduct(N_dyn_);
  const Eigen::Matrix<double, kNv, 3> MinvJt = Minv_.lazyProduct(Jd.transpose());
  const Eigen::Matrix<double, kNv, 3> Jd_bar = MinvJt.lazyProduct(SymPinv<Mat3>(Jd.lazyProduct(MinvJt)));
  qdd_ += Jd_bar * (xdd_cmd - J * qdd_);
  const Eigen::Matrix<double, kNv, 3> NJd_bar = N_dyn_.lazyProduct(Jd_bar);
  N_dyn_ -= NJd_bar.lazyProduct(Jd);
}

void Wbic::Update(const RobotState& s, const WbicCommand& cmd, WbicOutput* out) {
  Evaluate(s);
  const Eigen::Map<const VecN> qvel(data_->qvel);

  // contact: the first priority, whose null space the tasks live in
  int nc = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) nc += cmd.stance[leg];
  Jc_.resize(3 * nc, kNv);
  for (int leg = 0, i = 0; leg < kNumLegs; ++leg) {
    if (cmd.stance[leg]) Jc_.middleRows<3>(3 * i++) = J_foot_[leg];
  }
  dq_.setZero();
  qd_cmd_.setZero();
  qdd_.setZero();
  N_kin_.setIdentity();
  N_dyn_.setIdentity();
  if (nc > 0) {
    using MatC = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxC, kMaxC>;
    using JacCt = Eigen::Matrix<double, kNv, Eigen::Dynamic, 0, kNv, kMaxC>;
    const MatC JJt = Jc_.lazyProduct(Jc_.transpose());
    const JacCt Jc_pinv = Jc_.transpose().lazyProduct(SymPinv<MatC>(JJt));
    N_kin_ -= Jc_pinv.lazyProduct(Jc_);
    const JacCt MinvJt = Minv_.lazyProduct(Jc_.transpose());
    const MatC JMJt = Jc_.lazyProduct(MinvJt);
    const JacCt Jc_bar = MinvJt.lazyProduct(SymPinv<MatC>(JMJt));
    N_dyn_ -= Jc_bar.lazyProduct(Jc_);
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
  VecC f_mpc(3 * nc);
  for (int leg = 0, i = 0; leg < kNumLegs; ++leg) {
    if (cmd.stance[leg]) f_mpc.segment<3>(3 * i++) = cmd.f_mpc_W[leg];
  }
  for (int i = 0; i < 6; ++i) qp_.H(i, i) = 2.0 * params_.w_base;
  for (int i = 6; i < n; ++i) qp_.H(i, i) = 2.0 * params_.w_force;
  qp_.A.topLeftCorner(6, 6) = M_.topLeftCorner<6, 6>();
  Eigen::Matrix<double, 6, 1> rhs = -(M_.topRows<6>() * qdd_ + h_.head<6>());
  if (nc > 0) {
    qp_.A.topRightCorner(6, 3 * nc) = -Jc_.leftCols<6>().transpose();
    rhs.noalias() += Jc_.leftCols<6>().transpose() * f_mpc;
  }
  qp_.lb.head<6>() = rhs;
  qp_.ub.head<6>() = rhs;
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
  VecQ delta = VecQ::Zero(n);
  if (out->qp_ok) delta = qp_result_.x;

  out->dq = dq_;
  out->qd_cmd = qd_cmd_;
  out->qdd_cmd = qdd_;
  VecN& qdd = out->qdd;
  qdd = qdd_;
  qdd.head<6>() += delta.head<6>();
  const VecC f = f_mpc + delta.tail(3 * nc);
  VecN tau = M_ * qdd + h_;
  if (nc > 0) tau.noalias() -= Jc_.transpose() * f;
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
