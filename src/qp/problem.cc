#include "qp/problem.h"

#include <cmath>

namespace mmc::qp {

void QpProblem::Resize(int n, int m) {
  H.setZero(n, n);
  g.setZero(n);
  A.setZero(m, n);
  lb.setConstant(m, -kInf);
  ub.setConstant(m, kInf);
  xl.setConstant(n, -kInf);
  xu.setConstant(n, kInf);
}

const char* ToString(QpStatus s) {
  switch (s) {
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kPrimalInfeasible: return "primal infeasible";
    case QpStatus::kDualInfeasible: return "dual infeasible";
    case QpStatus::kIterationLimit: return "iteration limit";
    case QpStatus::kInvalidInput: return "invalid input";
  }
  return "unknown";
}

std::string ValidateProblem(const QpProblem& p) {
  const auto n = p.g.size();
  const auto m = p.A.rows();
  if (n == 0) return "no variables";
  if (p.H.rows() != n || p.H.cols() != n) return "H is not n x n";
  if (p.A.cols() != n && m > 0) return "A does not have n columns";
  if (p.lb.size() != m || p.ub.size() != m) return "lb or ub does not have one entry per row of A";
  if (p.xl.size() != n || p.xu.size() != n) return "xl or xu does not have n entries";
  if (!p.H.allFinite() || !p.g.allFinite() || !p.A.allFinite()) return "H, g or A holds NaN or inf";
  if (p.lb.hasNaN() || p.ub.hasNaN() || p.xl.hasNaN() || p.xu.hasNaN()) return "a bound is NaN";
  const double scale = 1.0 + p.H.cwiseAbs().maxCoeff();
  if ((p.H - p.H.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) return "H is not symmetric";
  return "";
}

void ComputeResiduals(const QpProblem& p, QpResult* r) {
  // loops rather than vector expressions: no temporaries, so no allocation
  const Eigen::VectorXd& x = r->x;
  const int n = p.num_vars(), m = p.num_rows();
  double objective = 0, primal = 0, dual = 0;
  for (int i = 0; i < m; ++i) {
    const double ax = p.A.row(i).dot(x);
    primal = std::max({primal, p.lb[i] - ax, ax - p.ub[i]});
  }
  for (int j = 0; j < n; ++j) {
    const double hx = p.H.row(j).dot(x);
    objective += x[j] * (0.5 * hx + p.g[j]);
    primal = std::max({primal, p.xl[j] - x[j], x[j] - p.xu[j]});
    const double aty = m > 0 ? p.A.col(j).dot(r->y) : 0.0;
    dual = std::max(dual, std::abs(hx + p.g[j] + aty + r->z[j]));
  }
  r->objective = objective;
  r->primal_residual = primal;
  r->dual_residual = dual;
}

}  // namespace mmc::qp
