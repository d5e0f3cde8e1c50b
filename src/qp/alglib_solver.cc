#include "qp/alglib_solver.h"

#include <optimization.h>

#include <cmath>

namespace mmc::qp {
namespace {

double Finite(double v) {
  if (v == kInf) return alglib::fp_posinf;
  if (v == -kInf) return alglib::fp_neginf;
  return v;
}

}  // namespace

QpStatus AlglibDenseIpmSolver::Solve(const QpProblem& p, QpResult* res) {
  res->message.clear();
  const std::string invalid = ValidateProblem(p);
  if (!invalid.empty()) {
    res->message = invalid;
    return res->status = QpStatus::kInvalidInput;
  }
  const int n = p.num_vars(), m = p.num_rows();
  try {
    alglib::real_2d_array h;
    h.setlength(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) h[i][j] = p.H(i, j);
    }
    alglib::real_1d_array g, xl, xu, x;
    g.setlength(n);
    xl.setlength(n);
    xu.setlength(n);
    for (int j = 0; j < n; ++j) {
      g[j] = p.g[j];
      xl[j] = Finite(p.xl[j]);
      xu[j] = Finite(p.xu[j]);
    }
    alglib::minqpstate state;
    alglib::minqpcreate(n, state);
    alglib::minqpsetquadraticterm(state, h);
    alglib::minqpsetlinearterm(state, g);
    alglib::minqpsetbc(state, xl, xu);
    if (m > 0) {
      alglib::real_2d_array a;
      alglib::real_1d_array al, au;
      a.setlength(m, n);
      al.setlength(m);
      au.setlength(m);
      for (int i = 0; i < m; ++i) {
        for (int j = 0; j < n; ++j) a[i][j] = p.A(i, j);
        al[i] = Finite(p.lb[i]);
        au[i] = Finite(p.ub[i]);
      }
      alglib::minqpsetlc2dense(state, a, al, au, m);
    }
    alglib::minqpsetscaleautodiag(state);
    alglib::minqpsetalgodenseipm(state, eps_);
    alglib::minqpoptimize(state);
    alglib::minqpreport rep;
    alglib::minqpresults(state, x, rep);
    res->iterations = static_cast<int>(rep.outeriterationscount + rep.inneriterationscount);
    const int code = static_cast<int>(rep.terminationtype);
    if (code == -4) {
      res->message = "ALGLIB: unbounded";
      return res->status = QpStatus::kDualInfeasible;
    }
    if (code == -3 || code == -2) {
      res->message = "ALGLIB: infeasible (termination " + std::to_string(code) + ")";
      return res->status = QpStatus::kPrimalInfeasible;
    }
    if (code <= 0) {
      res->message = "ALGLIB: termination " + std::to_string(code);
      return res->status = QpStatus::kInvalidInput;
    }
    res->x.resize(n);
    res->z.resize(n);
    res->y.resize(m);
    for (int j = 0; j < n; ++j) {
      res->x[j] = x[j];
      res->z[j] = rep.lagbc[j];
    }
    for (int i = 0; i < m; ++i) res->y[i] = rep.laglc[i];
    res->status = code == 5 ? QpStatus::kIterationLimit : QpStatus::kOptimal;
  } catch (const alglib::ap_error& e) {
    res->message = "ALGLIB: " + e.msg;
    return res->status = QpStatus::kInvalidInput;
  }
  ComputeResiduals(p, res);
  return res->status;
}

}  // namespace mmc::qp
