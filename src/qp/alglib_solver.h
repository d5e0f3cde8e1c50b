// The reference: ALGLIB's dense interior-point QP solver (DENSE-IPM) behind our
// interface. GPL; kept in the mmc_qp_alglib target, used by tests and benchmarks.
#pragma once

#include "qp/problem.h"

namespace mmc::qp {

class AlglibDenseIpmSolver final : public QpSolver {
 public:
  // eps: ALGLIB's stopping tolerance on the scaled KKT conditions.
  explicit AlglibDenseIpmSolver(double eps = 1e-12) : eps_(eps) {}

  const char* name() const override { return "alglib-dense-ipm"; }
  QpStatus Solve(const QpProblem& p, QpResult* result) override;

 private:
  double eps_;
};

}  // namespace mmc::qp
