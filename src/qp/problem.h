// Dense convex quadratic programs:
//
//   minimise    1/2 x^T H x + g^T x        x in R^n, H (n x n) symmetric PSD
//   subject to  lb <= A x <= ub            A (m x n); lb_i = ub_i makes row i an equality
//               xl <= x <= xu              infinite entries mean no bound
//
// Multipliers follow the convention  H x + g + A^T y + z = 0,  with y_i >= 0 where row i
// is at its upper bound, y_i <= 0 at its lower bound (z likewise for the bounds).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

namespace mmc::qp {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct QpProblem {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A;
  Eigen::VectorXd lb, ub;
  Eigen::VectorXd xl, xu;

  int num_vars() const { return static_cast<int>(g.size()); }
  int num_rows() const { return static_cast<int>(A.rows()); }
  // Sizes everything for n variables and m rows: zero H, g, A; free rows and bounds.
  void Resize(int n, int m);
};

enum class QpStatus {
  kOptimal,
  kPrimalInfeasible,
  kDualInfeasible,    // unbounded below
  kIterationLimit,
  kInvalidInput,      // NaN/inf data, wrong sizes, H not symmetric PSD
};

const char* ToString(QpStatus s);

struct QpResult {
  QpStatus status = QpStatus::kInvalidInput;
  Eigen::VectorXd x, y, z;
  int iterations = 0;
  double objective = 0.0;
  double primal_residual = 0.0;  // max violation of rows and bounds
  double dual_residual = 0.0;    // ||H x + g + A^T y + z||_inf
  std::string message;           // why, when not optimal
};

// Checks sizes and finiteness; returns "" or the first problem found.
std::string ValidateProblem(const QpProblem& p);

// Fills objective, primal_residual and dual_residual of r from r.x, r.y, r.z.
void ComputeResiduals(const QpProblem& p, QpResult* r);

// The common interface of our solver and the reference.
class QpSolver {
 public:
  virtual ~QpSolver() = default;
  virtual const char* name() const = 0;
  // Solves p into *result; result's vectors are resized only when their size changes.
  virtual QpStatus Solve(const QpProblem& p, QpResult* result) = 0;
};

}  // namespace mmc::qp
