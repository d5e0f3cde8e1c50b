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
    : model_(nominal), index_(&robot.index), base_col_(robot.index.root_dof), params_(params), mu_(mu),
      data_(nominal) {
  CheckParams(params_, "wbic");
  // the tasks multiply blocks of columns: the base's six, and each leg's three, contiguous
  for (int leg = 0; leg < kNumLegs; ++leg) {
    leg_col_[leg] = robot.index.dof_adr[kJointsPerLeg * leg];
    for (int j = 1; j < kJointsPerLeg; ++j) {
      if (robot.index.dof_adr[kJointsPerLeg * leg + j] != leg_col_[leg] + j) {
        throw ConfigError("wbic: the joints of leg " + std::to_string(leg) + " are not consecutive degrees of freedom");
      }
    }
  }
  jacp_.resize(3, kNv);
  jacr_.resize(3, kNv);
}

void Wbic::Evaluate(const RobotState& s) {
  mjData* d = data_.get();
  index_->WritePose(s.p_WB, s.q_WB, s.q, d->qpos);
  double* qvel = d->qvel + index_->root_dof;
  for (int k = 0; k < 3; ++k) qvel[k] = s.v_WB[k], qvel[3 + k] = s.w_B[k];
  for (int k = 0; k < kNumJoints; ++k) d->qvel[index_->dof_adr[k]] = s.qd[k];
  // the pieces of mj_forward the dynamics need: no collision, no constraint
  mj_kinematics(model_, d);
  mj_comPos(model_, d);
  mj_crb(model_, d);
  mj_comVel(model_, d);
  mj_fullM(model_, M_.data(), d->qM);  // symmetric: row- or column-major alike
  mj_rne(model_, d, 0, h_.data());
  InvertTreeMassMatrix(M_, base_col_, leg_col_, &Minv_);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    mj_jacSite(model_, d, jacp_.data(), nullptr, index_->foot_site[leg]);
    J_foot_[leg] = jacp_;
  }
  mj_jacBody(model_, d, jacp_.data(), jacr_.data(), index_->body_id);
  J_body_pos_ = jacp_;
  J_body_ori_ = jacr_;
}

void Wbic::InvertTreeMassMatrix(const MatN& M, int base_col, const std::array<int, kNumLegs>& leg_cols,
                                MatN* inv) {
  // M is positive definite (armature on every joint), and so are its blocks
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  const int b = base_col;
  std::array<Mat3, kNumLegs> D_inv;
  std::array<Eigen::Matrix<double, 6, 3>, kNumLegs> BD_inv;  // B_l D_l^-1
  Mat6 S = M.block<6, 6>(b, b);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int l = leg_cols[leg];
    InvertSpd(Mat3(M.block<3, 3>(l, l)), 0.0, &D_inv[leg]);
    BD_inv[leg] = M.block<6, 3>(b, l).lazyProduct(D_inv[leg]);
    S.noalias() -= BD_inv[leg].lazyProduct(M.block<6, 3>(b, l).transpose());
  }
  Mat6 S_inv;
  InvertSpd(S, 0.0, &S_inv);
  inv->block<6, 6>(b, b) = S_inv;
  std::array<Eigen::Matrix<double, 6, 3>, kNumLegs> off;  // -S^-1 B_l D_l^-1
  for (int leg = 0; leg < kNumLegs; ++leg) {
    off[leg] = -S_inv.lazyProduct(BD_inv[leg]);
    inv->block<6, 3>(b, leg_cols[leg]) = off[leg];
    inv->block<3, 6>(leg_cols[leg], b) = off[leg].transpose();
  }
  for (int i = 0; i < kNumLegs; ++i) {
    for (int j = 0; j < kNumLegs; ++j) {
      // D^-1 B^T S^-1 B D^-1 = (B_i D_i^-1)^T S^-1 (B_j D_j^-1) = -(B_i D_i^-1)^T off_j
      Mat3 block = -BD_inv[i].transpose().lazyProduct(off[j]);
      if (i == j) block += D_inv[i];
      inv->block<3, 3>(leg_cols[i], leg_cols[j]) = block;
    }
  }
}

Wbic::Task Wbic::BodyTask(const Jac3& J) const {
  Task t;
  t.J = &J;
  return t;
}

Wbic::Task Wbic::FootTask(int leg) const {
  Task t = BodyTask(J_foot_[leg]);
  t.leg_col = leg_col_[leg];
  return t;
}

template <class X>
Eigen::Matrix<double, 3, X::ColsAtCompileTime> Wbic::Times(const Task& t, const X& x) const {
  Eigen::Matrix<double, 3, X::ColsAtCompileTime> out =
      t.J->template middleCols<6>(base_col_).lazyProduct(x.template middleRows<6>(base_col_));
  if (t.leg_col >= 0) {
    out.noalias() += t.J->template middleCols<kJointsPerLeg>(t.leg_col).lazyProduct(
        x.template middleRows<kJointsPerLeg>(t.leg_col));
  }
  return out;
}

void Wbic::AddTask(const Task& t) {
  using Cols3 = Eigen::Matrix<double, kNv, 3>;
  // kinematic pass: N <- N (I - Jk^+ Jk) = N - Jk^+ Jk, since N Jk^+ = Jk^+
  const Jac3 Jk = Times(t, N_kin_);
  const Cols3 Jk_pinv = Jk.transpose().lazyProduct(SymPinv<Mat3>(Jk.lazyProduct(Jk.transpose())));
  dq_ += Jk_pinv * (t.e - Times(t, dq_));
  qd_cmd_ += Jk_pinv * (t.xd_des - Times(t, qd_cmd_));
  N_kin_.noalias() -= Jk_pinv.lazyProduct(Jk);
  // acceleration pass, dynamically consistent: J_bar = M^-1 Jd^T (Jd M^-1 Jd^T)^+, and
  // N <- N - J_bar Jd, since N J_bar = J_bar
  const Jac3 Jd = Times(t, N_dyn_);
  const Cols3 MinvJt = Minv_.lazyProduct(Jd.transpose());
  const Cols3 Jd_bar = MinvJt.lazyProduct(SymPinv<Mat3>(Jd.lazyProduct(MinvJt)));
  qdd_ += Jd_bar * (t.xdd_cmd - Times(t, qdd_));
  N_dyn_.noalias() -= Jd_bar.lazyProduct(Jd);
}

int Wbic::ContactNullSpaces(const WbicCommand& cmd) {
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
  return nc;
}

void Wbic::AddTasks(const RobotState& s, const WbicCommand& cmd) {
  const Eigen::Map<const VecN> qvel(data_->qvel);
  // body orientation: the error as a rotation vector in W
  const Eigen::AngleAxisd err(RotationFromRpy(cmd.rpy_des) * s.R_WB.transpose());
  Task ori = BodyTask(J_body_ori_);
  ori.e = err.angle() * err.axis();
  ori.xd_des = cmd.w_des_W;
  ori.xdd_cmd = params_.kp_ori * ori.e + params_.kd_ori * (cmd.w_des_W - s.w_WB);
  AddTask(ori);
  // body position
  Task pos = BodyTask(J_body_pos_);
  pos.e = cmd.p_des_W - s.p_WB;
  pos.xd_des = cmd.v_des_W;
  pos.xdd_cmd = params_.kp_pos * pos.e + params_.kd_pos * (cmd.v_des_W - s.v_WB);
  AddTask(pos);
  // swing feet
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (cmd.stance[leg]) continue;
    const FootTarget& target = cmd.swing[leg];
    Task foot = FootTask(leg);
    foot.e = target.p - s.p_WF[leg];
    foot.xd_des = target.v;
    const Vec3 v = Times(foot, qvel);
    foot.xdd_cmd = target.a + params_.kp_swing * foot.e + params_.kd_swing * (target.v - v);
    AddTask(foot);
  }
}

void Wbic::Update(const RobotState& s, const WbicCommand& cmd, WbicOutput* out) {
  Evaluate(s);
  // contact: the first priority, whose null space the tasks live in
  const int nc = ContactNullSpaces(cmd);
  AddTasks(s, cmd);

  // QP: relax the base acceleration and the MPC forces so that the base rows of the
  // dynamics hold. Those rows, A d_fb - Jc_b^T d_f = rhs with A the base block of M, give
  // d_fb = c + G d_f (c = A^-1 rhs, G = A^-1 Jc_b^T), so the QP is over d_f alone:
  //   min w_b |c + G d_f|^2 + w_f |d_f|^2  s.t. the pyramid and bounds on f_mpc + d_f
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Base6C = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxC>;
  const int n = 3 * nc;
  VecC f_mpc(n);
  for (int leg = 0, i = 0; leg < kNumLegs; ++leg) {
    if (cmd.stance[leg]) f_mpc.segment<3>(3 * i++) = cmd.f_mpc_W[leg];
  }
  Mat6 A_inv;
  InvertSpd(Mat6(M_.block<6, 6>(base_col_, base_col_)), 0.0, &A_inv);
  Eigen::Matrix<double, 6, 1> rhs = -(M_.middleRows<6>(base_col_).lazyProduct(qdd_) + h_.segment<6>(base_col_));
  const Base6C Jc_bt = Jc_.middleCols<6>(base_col_).transpose();
  if (nc > 0) rhs.noalias() += Jc_bt.lazyProduct(f_mpc);
  const Eigen::Matrix<double, 6, 1> c = A_inv.lazyProduct(rhs);
  const Base6C G = A_inv.lazyProduct(Jc_bt);
  VecC d_f = VecC::Zero(n);
  out->qp_ok = true;
  if (nc > 0) {
    qp_.Resize(n, 4 * nc);
    qp_.H.noalias() = (2.0 * params_.w_base) * G.transpose().lazyProduct(G);
    qp_.H.diagonal().array() += 2.0 * params_.w_force;
    qp_.g.noalias() = (2.0 * params_.w_base) * G.transpose().lazyProduct(c);
    for (int i = 0; i < nc; ++i) {
      const int row = 4 * i, col = 3 * i;
      qp::SetFrictionPyramid(&qp_, row, col, mu_, params_.fz_max_n);
      // the rows constrain f_mpc + d_f: move the MPC part to the bounds
      for (int r = row; r < row + 4; ++r) {
        const double a_f = qp_.A.row(r).segment<3>(col).dot(f_mpc.segment<3>(col));
        qp_.lb[r] -= a_f;
        qp_.ub[r] -= a_f;
      }
      qp_.xl[col + 2] -= f_mpc[col + 2];
      qp_.xu[col + 2] -= f_mpc[col + 2];
    }
    out->qp_ok = solver_.Solve(qp_, &qp_result_) == qp::QpStatus::kOptimal;
    if (out->qp_ok) d_f = qp_result_.x;
  }
  // a failed QP relaxes nothing
  const Eigen::Matrix<double, 6, 1> d_fb =
      out->qp_ok ? Eigen::Matrix<double, 6, 1>(c + G.lazyProduct(d_f)) : Eigen::Matrix<double, 6, 1>::Zero();

  out->dq = dq_;
  out->qd_cmd = qd_cmd_;
  out->qdd_cmd = qdd_;
  VecN& qdd = out->qdd;
  qdd = qdd_;
  qdd.segment<6>(base_col_) += d_fb;
  const VecC f = f_mpc + d_f;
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
