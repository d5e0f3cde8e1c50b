#include "qp/dual_active_set.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace mmc::qp {

DualActiveSetSolver::DualActiveSetSolver(const DualActiveSetParams& params) : params_(params) {}

void DualActiveSetSolver::Reserve(int n, int m) {
  if (n == n_ && m == m_) return;
  n_ = n;
  m_ = m;
  llt_ = Eigen::LLT<Eigen::MatrixXd>(n);
  H_reg_.resize(n, n);
  J_.resize(n, n);
  R_.resize(n, n);
  for (Eigen::VectorXd* v : {&x_, &d_, &z_, &r_, &u_, &tmp_, &g_prox_, &x_prev_}) v->resize(n);
  ax_.resize(m);
  w_.resize(n);
  row_norm_.resize(m);
  row_start_.resize(m + 1);
  col_.resize(static_cast<std::size_t>(m) * n);
  val_.resize(static_cast<std::size_t>(m) * n);
  active_row_.resize(n);
  active_side_.resize(n);
  is_active_.resize(m + n);
}

void DualActiveSetSolver::IndexRows(const QpProblem& p) {
  int k = 0;
  for (int i = 0; i < m_; ++i) {
    row_start_[i] = k;
    for (int j = 0; j < n_; ++j) {
      if (p.A(i, j) != 0.0) col_[k] = j, val_[k++] = p.A(i, j);
    }
  }
  row_start_[m_] = k;
}

double DualActiveSetSolver::RowValue(int row, const Eigen::VectorXd& x) const {
  if (row >= m_) return x[row - m_];
  double v = 0;
  for (int k = row_start_[row]; k < row_start_[row + 1]; ++k) v += val_[k] * x[col_[k]];
  return v;
}

void DualActiveSetSolver::NormalTimesJ(int row, int side) {
  const double sign = side < 0 ? -1.0 : 1.0;
  if (row < m_) {
    // d = J^T a over the row's non-zeros: friction rows have two
    d_.setZero();
    for (int k = row_start_[row]; k < row_start_[row + 1]; ++k) {
      d_ += (sign * val_[k]) * J_.row(col_[k]).transpose();
    }
  } else {
    d_ = sign * J_.row(row - m_).transpose();
  }
}

bool DualActiveSetSolver::AddToActiveSet(int row, int side, double u) {
  // one Householder reflection P of the trailing n - q coordinates zeroes d[q+1..] of
  // d = J^T n; J's trailing columns follow, J2 <- J2 P, so that J^T n stays d
  const int tail = n_ - q_;
  if (tail > 1) {
    auto v = d_.tail(tail);
    const double norm = v.norm();
    if (norm > 0.0) {
      const double alpha = v[0] > 0 ? -norm : norm;
      v[0] -= alpha;
      const double beta = 2.0 / v.squaredNorm();
      auto J2 = J_.rightCols(tail);
      w_.noalias() = J2 * v;
      J2.noalias() -= (beta * w_) * v.transpose();
      v.setZero();
      v[0] = alpha;
    }
  }
  if (std::abs(d_[q_]) <= 1e-14 * d_.head(q_ + 1).norm()) return false;  // dependent
  R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
  active_row_[q_] = row;
  active_side_[q_] = static_cast<std::int8_t>(side);
  u_[q_] = u;
  is_active_[row] = 1;
  ++q_;
  return true;
}

void DualActiveSetSolver::DropFromActiveSet(int k) {
  is_active_[active_row_[k]] = 0;
  for (int j = k; j + 1 < q_; ++j) {
    R_.col(j).head(q_) = R_.col(j + 1).head(q_);
    active_row_[j] = active_row_[j + 1];
    active_side_[j] = active_side_[j + 1];
    u_[j] = u_[j + 1];
  }
  --q_;
  // R is now upper Hessenberg from column k: rotate rows (j, j+1) back to triangular
  for (int j = k; j < q_; ++j) {
    const double a = R_(j, j), b = R_(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::sqrt(a * a + b * b);
    const double c = a / h, s = b / h;
    R_(j, j) = h;
    R_(j + 1, j) = 0.0;
    for (int col = j + 1; col < q_; ++col) {
      const double rj = R_(j, col), rj1 = R_(j + 1, col);
      R_(j, col) = c * rj + s * rj1;
      R_(j + 1, col) = -s * rj + c * rj1;
    }
    for (int i = 0; i < n_; ++i) {
      const double x = J_(i, j), y = J_(i, j + 1);
      J_(i, j) = c * x + s * y;
      J_(i, j + 1) = -s * x + c * y;
    }
  }
}

QpStatus DualActiveSetSolver::SolveFactored(const QpProblem& p, const Eigen::VectorXd& g,
                                            QpResult* res) {
  const int n = n_, m = m_;
  // J = L^-T, so that J J^T = H^-1; the unconstrained minimum is -H^-1 g
  J_.setIdentity();
  llt_.matrixU().solveInPlace(J_);
  tmp_.noalias() = J_.transpose() * g;
  x_.noalias() = -J_ * tmp_;
  q_ = 0;
  std::fill(is_active_.begin(), is_active_.end(), 0);
  row_norm_ = p.A.rowwise().norm();
  IndexRows(p);

  auto lower = [&](int row) { return row < m ? p.lb[row] : p.xl[row - m]; };
  auto upper = [&](int row) { return row < m ? p.ub[row] : p.xu[row - m]; };
  auto tol = [&](double b) { return params_.feasibility_tol * (1.0 + std::abs(b)); };

  // the step of the primal-dual pair for the constraint whose d = J^T n is in d_
  auto directions = [&]() {
    if (q_ < n) {
      z_.noalias() = J_.rightCols(n - q_) * d_.tail(n - q_);
    } else {
      z_.setZero();
    }
    r_.head(q_) = d_.head(q_);
    R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(r_.head(q_));
  };

  // equalities first: full steps, never dropped
  for (int row = 0; row < m + n; ++row) {
    const double lo = lower(row), hi = upper(row);
    if (lo > hi) {
      res->message = "row " + std::to_string(row) + " has lower bound > upper bound";
      return QpStatus::kPrimalInfeasible;
    }
    if (lo != hi) continue;
    if (!std::isfinite(lo)) {
      res->message = "row " + std::to_string(row) + " is fixed at an infinite value";
      return QpStatus::kPrimalInfeasible;
    }
    NormalTimesJ(row, +1);
    directions();
    const double s = RowValue(row, x_) - lo;
    const double zn = d_.tail(n - q_).squaredNorm();
    if (zn <= 1e-14 * d_.squaredNorm()) {
      // dependent on the equalities already active: redundant, or inconsistent
      if (std::abs(s) <= 1e3 * tol(lo)) {
        is_active_[row] = 1;
        continue;
      }
      res->message = "equality row " + std::to_string(row) + " contradicts the others";
      return QpStatus::kPrimalInfeasible;
    }
    const double t = -s / zn;
    x_ += t * z_;
    u_.head(q_) -= t * r_.head(q_);
    AddToActiveSet(row, 0, t);
  }

  while (true) {
    // the most violated inequality, by violation per unit normal
    int row = -1, side = 0;
    double worst = 0.0, b = 0.0;
    for (int i = 0; i < m; ++i) ax_[i] = RowValue(i, x_);
    for (int i = 0; i < m + n; ++i) {
      if (is_active_[i]) continue;
      const double v = i < m ? ax_[i] : x_[i - m];
      const double norm = i < m ? row_norm_[i] : 1.0;
      if (norm == 0.0) continue;  // an empty row holds if its bounds hold, checked above
      const double lo = lower(i), hi = upper(i);
      if (lo - v > tol(lo) && (lo - v) / norm > worst) worst = (lo - v) / norm, row = i, side = 1, b = lo;
      if (v - hi > tol(hi) && (v - hi) / norm > worst) worst = (v - hi) / norm, row = i, side = -1, b = hi;
    }
    if (row < 0) break;

    double u_plus = 0.0;
    while (true) {
      if (++iterations_ > params_.max_iterations) {
        res->message = "more than " + std::to_string(params_.max_iterations) + " active-set changes";
        return QpStatus::kIterationLimit;
      }
      NormalTimesJ(row, side);
      directions();
      // dual step: the first active inequality whose multiplier would turn negative
      const double r_eps = 1e-13 * std::max(1.0, q_ ? r_.head(q_).cwiseAbs().maxCoeff() : 0.0);
      double t1 = kInf;
      int k = -1;
      for (int j = 0; j < q_; ++j) {
        if (active_side_[j] != 0 && r_[j] > r_eps && u_[j] / r_[j] < t1) {
          t1 = u_[j] / r_[j];
          k = j;
        }
      }
      // primal step: to the constraint's boundary along z (n^T z = |d2|^2)
      const double zn = d_.tail(n - q_).squaredNorm();
      const double slack = side * (RowValue(row, x_) - b);
      const double t2 = zn > 1e-14 * d_.squaredNorm() ? -slack / zn : kInf;
      const double t = std::min(t1, t2);
      if (t == kInf) {
        res->message = (row < m ? "row " : "bound ") + std::to_string(row < m ? row : row - m) +
                       " cannot be satisfied with the active constraints";
        return QpStatus::kPrimalInfeasible;
      }
      if (t2 < kInf) x_ += t * z_;
      u_.head(q_) -= t * r_.head(q_);
      u_plus += t;
      if (t2 <= t1) {
        if (!AddToActiveSet(row, side, u_plus)) {
          res->message = "lost the rank of the active set";
          return QpStatus::kIterationLimit;
        }
        break;
      }
      DropFromActiveSet(k);
    }
  }

  // multipliers in the convention H x + g + A^T y + z = 0
  res->x = x_;
  res->y.setZero(m);
  res->z.setZero(n);
  for (int j = 0; j < q_; ++j) {
    const int row = active_row_[j];
    const double y = active_side_[j] < 0 ? u_[j] : -u_[j];
    if (row < m) {
      res->y[row] = y;
    } else {
      res->z[row - m] = y;
    }
  }
  return QpStatus::kOptimal;
}

QpStatus DualActiveSetSolver::Solve(const QpProblem& p, QpResult* res) {
  iterations_ = 0;
  res->message.clear();
  const std::string invalid = ValidateProblem(p);
  if (!invalid.empty()) {
    res->status = QpStatus::kInvalidInput;
    res->message = invalid;
    res->iterations = 0;
    res->x.setZero(p.g.size());
    return res->status;
  }
  const int n = p.num_vars(), m = p.num_rows();
  Reserve(n, m);
  if (res->x.size() != n) res->x.resize(n);
  if (res->z.size() != n) res->z.resize(n);
  if (res->y.size() != m) res->y.resize(m);

  llt_.compute(p.H);
  QpStatus status;
  if (llt_.info() == Eigen::Success) {
    status = SolveFactored(p, p.g, res);
  } else {
    // singular: positive semidefinite, or not convex at all
    const double scale = std::max(1.0, p.H.diagonal().cwiseAbs().maxCoeff());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(p.H, Eigen::EigenvaluesOnly);
    if (eig.eigenvalues().minCoeff() < -1e-9 * scale) {
      res->status = QpStatus::kInvalidInput;
      res->message = "H is not positive semidefinite";
      res->x.setZero();
      return res->status;
    }
    // proximal point: x_{k+1} = argmin f(x) + rho/2 |x - x_k|^2 over the constraints
    const double rho = params_.prox_rho * scale;
    H_reg_ = p.H;
    H_reg_.diagonal().array() += rho;
    llt_.compute(H_reg_);
    x_prev_.setZero();
    status = QpStatus::kIterationLimit;
    for (int k = 0; k < params_.max_prox_iterations; ++k) {
      g_prox_ = p.g - rho * x_prev_;
      const QpStatus s = SolveFactored(p, g_prox_, res);
      if (s != QpStatus::kOptimal) {
        status = s;
        break;
      }
      const double size = res->x.cwiseAbs().maxCoeff();
      if (size > 1e9) {
        status = QpStatus::kDualInfeasible;
        res->message = "the objective is unbounded below on the feasible set";
        break;
      }
      const double step = (res->x - x_prev_).cwiseAbs().maxCoeff();
      x_prev_ = res->x;
      if (step <= 1e-12 * (1.0 + size)) {
        status = QpStatus::kOptimal;
        break;
      }
    }
    if (status == QpStatus::kIterationLimit && res->message.empty()) {
      res->message = "the proximal iterations did not settle";
    }
  }
  res->status = status;
  res->iterations = iterations_;
  if (status == QpStatus::kOptimal) {
    ComputeResiduals(p, res);
  } else {
    // a failed solve still hands back defined numbers: the last iterate, no multipliers
    if (x_.allFinite()) {
      res->x = x_;
    } else {
      res->x.setZero();
    }
    res->y.setZero();
    res->z.setZero();
  }
  return status;
}

}  // namespace mmc::qp
