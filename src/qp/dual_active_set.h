// Our QP solver: the dual active-set method of Goldfarb and Idnani (1983).
//
// Why this method for the MPC and WBIC problems (tens to ~200 variables, friction-
// pyramid rows and bounds, H positive definite):
// - it starts from the unconstrained minimum -H^-1 g and adds only the constraints that
//   are violated; a friction-pyramid QP has few active rows, so it takes few steps;
// - each step costs O(n^2) through the factors J = L^-T Q and the triangular R of the
//   active normals, updated by Householder reflections (on adding) and Givens rotations
//   (on dropping), so a solve is exact to rounding (no
//   interior-point tolerance), and infeasibility is detected exactly;
// - bounds are rows e_j^T x, whose products with J are row reads, so bounds are cheap.
// The one O(n^3) part is the Cholesky factor of H at the start of each solve.
//
// Positive semidefinite, singular H is handled by proximal-point iterations on
// H + rho I; a problem unbounded below is reported as dual infeasible.
//
// A workspace sized for (n, m) on first use is reused, so repeated solves of a problem
// of the same size allocate nothing.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "qp/problem.h"

namespace mmc::qp {

struct DualActiveSetParams {
  int max_iterations = 5000;      // active-set changes per solve
  double feasibility_tol = 1e-11; // a row is violated past tol * (1 + |bound|)
  double prox_rho = 1e-7;         // proximal weight, relative to max |H_ii|, for singular H
  int max_prox_iterations = 500;
};

class DualActiveSetSolver final : public QpSolver {
 public:
  explicit DualActiveSetSolver(const DualActiveSetParams& params = {});

  const char* name() const override { return "dual-active-set"; }
  QpStatus Solve(const QpProblem& p, QpResult* result) override;

 private:
  void Reserve(int n, int m);
  // Solves with H factored in llt_ and the linear term g, warm nothing.
  QpStatus SolveFactored(const QpProblem& p, const Eigen::VectorXd& g, QpResult* r);
  // The non-zeros of A by row, so that products with its rows are sparse.
  void IndexRows(const QpProblem& p);
  // d = J^T n for constraint (row, side): n = side * a_row.
  void NormalTimesJ(int row, int side);
  // a_row^T x; rows m.. are the bounds.
  double RowValue(int row, const Eigen::VectorXd& x) const;
  bool AddToActiveSet(int row, int side, double u);
  void DropFromActiveSet(int k);

  DualActiveSetParams params_;
  int n_ = -1, m_ = -1;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd H_reg_;  // H + rho I, for singular H
  Eigen::MatrixXd J_, R_;
  Eigen::VectorXd x_, d_, z_, r_, u_, tmp_, g_prox_, x_prev_;
  Eigen::VectorXd ax_, row_norm_;  // A x and the row norms of A, per row
  Eigen::VectorXd w_;              // J2 v, for the Householder update
  std::vector<int> row_start_, col_;  // A's non-zeros, compressed by row
  std::vector<double> val_;
  int q_ = 0;                        // active constraints
  std::vector<int> active_row_;      // rows 0..m-1 of A, then m + j for bound j
  std::vector<std::int8_t> active_side_;  // +1 lower (a x >= lb), -1 upper, 0 equality
  std::vector<std::int8_t> is_active_;    // per row
  int iterations_ = 0;
};

}  // namespace mmc::qp
