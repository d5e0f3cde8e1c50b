// Our dual active-set solver against the ALGLIB reference, and its contract on bad,
// infeasible, unbounded and degenerate problems.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>

#include "qp/alglib_solver.h"
#include "qp/dual_active_set.h"
#include "support/qp_text.h"
#include "support/random_qp.h"

namespace mmc::qp {
namespace {

using testing::MpcShape;
using testing::RandomMpcQp;
using testing::RandomWbicQp;

struct Agreement {
  double worst_objective = 0, worst_x = 0, worst_kkt = 0;
  int checked_x = 0;
};

// Solves p with both solvers and folds the differences into *a.
void Compare(const QpProblem& p, Agreement* a, const std::string& label) {
  DualActiveSetSolver ours;
  AlglibDenseIpmSolver reference;
  QpResult r_ours, r_ref;
  ASSERT_EQ(ours.Solve(p, &r_ours), QpStatus::kOptimal) << label << ": " << r_ours.message;
  ASSERT_EQ(reference.Solve(p, &r_ref), QpStatus::kOptimal) << label << ": " << r_ref.message;
  const double scale = std::max(1.0, std::abs(r_ref.objective));
  a->worst_objective = std::max(a->worst_objective, std::abs(r_ours.objective - r_ref.objective) / scale);
  // x is compared where the solution is well determined: H's least eigenvalue bounds
  // |dx|^2 <= 2 |df| / lambda_min, so only well-conditioned problems pin x to 1e-5
  const double lambda_min =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(p.H, Eigen::EigenvaluesOnly).eigenvalues()[0];
  if (lambda_min > 1e-2) {
    a->worst_x = std::max(a->worst_x, (r_ours.x - r_ref.x).cwiseAbs().maxCoeff());
    ++a->checked_x;
  }
  a->worst_kkt = std::max({a->worst_kkt, r_ours.primal_residual, r_ours.dual_residual});
}

// The agreement bounds: objective within 1e-6 relative, x within 1e-5, KKT <= 1e-8.
void ExpectAgreement(const Agreement& a, const char* label) {
  std::printf("%s: worst objective rel diff %.2e, worst |dx| %.2e over %d, worst KKT %.2e\n",
              label, a.worst_objective, a.worst_x, a.checked_x, a.worst_kkt);
  EXPECT_LT(a.worst_objective, 1e-6) << label;
  EXPECT_LT(a.worst_x, 1e-5) << label;
  EXPECT_LE(a.worst_kkt, 1e-8) << label;
}

TEST(QpAgreementTest, MpcShapedProblemsMatchTheReference) {
  std::mt19937_64 rng(101);
  Agreement a;
  for (int i = 0; i < 500; ++i) {
    MpcShape shape;
    shape.horizon = 1 + i % 10;
    shape.eliminate_swing = i % 2 == 0;
    shape.alpha = (i % 3 == 0) ? 4e-5 : 0.05;  // MPC-like conditioning, and a well-posed one
    Compare(RandomMpcQp(rng, shape), &a, "mpc " + std::to_string(i));
  }
  ExpectAgreement(a, "mpc");
  EXPECT_GT(a.checked_x, 200);
}

TEST(QpAgreementTest, WbicShapedProblemsMatchTheReference) {
  std::mt19937_64 rng(202);
  Agreement a;
  for (int i = 0; i < 500; ++i) Compare(RandomWbicQp(rng, 1 + i % 4), &a, "wbic " + std::to_string(i));
  ExpectAgreement(a, "wbic");
  EXPECT_EQ(a.checked_x, 500);
}

TEST(QpAgreementTest, RecordedTrotProblemsMatchTheReference) {
  // MPC and WBIC QPs recorded from trots in place and at 1 m/s, nominal and loaded
  const auto qps = testing::ReadQps(std::string(MMC_TEST_DATA_DIR) + "/trot_qps.txt");
  ASSERT_EQ(qps.size(), 16u);
  Agreement a;
  for (const auto& q : qps) Compare(q.problem, &a, q.name);
  ExpectAgreement(a, "recorded");
}

QpProblem Box2d() {
  QpProblem p;
  p.Resize(2, 0);
  p.H.setIdentity();
  p.g << -3.0, -1.0;
  return p;
}

TEST(QpContractTest, SmallProblemsSolveExactly) {
  // min 1/2|x|^2 - 3 x1 - x2, x1 + x2 <= 2: x = (2, 0), y = 1
  QpProblem p = Box2d();
  p.A.resize(1, 2);
  p.A << 1.0, 1.0;
  p.lb.setConstant(1, -kInf);
  p.ub.setConstant(1, 2.0);
  DualActiveSetSolver s;
  QpResult r;
  ASSERT_EQ(s.Solve(p, &r), QpStatus::kOptimal);
  EXPECT_NEAR(r.x[0], 2.0, 1e-14);
  EXPECT_NEAR(r.x[1], 0.0, 1e-14);
  EXPECT_NEAR(r.y[0], 1.0, 1e-14);
  EXPECT_NEAR(r.objective, 2.0 - 6.0, 1e-14);
  EXPECT_LT(r.dual_residual, 1e-14);
}

TEST(QpContractTest, InfeasibleProblemsReportInfeasible) {
  DualActiveSetSolver s;
  QpResult r;
  // x1 + x2 >= 3 and x1 + x2 <= 1 as two rows
  QpProblem p = Box2d();
  p.A.resize(2, 2);
  p.A << 1, 1, 1, 1;
  p.lb.resize(2);
  p.ub.resize(2);
  p.lb << 3, -kInf;
  p.ub << kInf, 1;
  EXPECT_EQ(s.Solve(p, &r), QpStatus::kPrimalInfeasible);
  EXPECT_FALSE(r.message.empty());
  // a row against the bounds
  p = Box2d();
  p.A.resize(1, 2);
  p.A << 1, 1;
  p.lb.setConstant(1, 5.0);
  p.ub.setConstant(1, kInf);
  p.xu.setConstant(2, 1.0);
  EXPECT_EQ(s.Solve(p, &r), QpStatus::kPrimalInfeasible);
  // crossed bounds, inconsistent equalities
  p = Box2d();
  p.xl[0] = 2.0, p.xu[0] = 1.0;
  r.x.setConstant(2, std::nan(""));  // whatever the caller left there is overwritten
  EXPECT_EQ(s.Solve(p, &r), QpStatus::kPrimalInfeasible);
  EXPECT_TRUE(r.x.allFinite());
  p = Box2d();
  p.A.resize(2, 2);
  p.A << 1, 1, 2, 2;
  p.lb.resize(2);
  p.lb << 1, 3;
  p.ub = p.lb;
  EXPECT_EQ(s.Solve(p, &r), QpStatus::kPrimalInfeasible);
  // a WBIC problem whose base must be pulled down harder than gravity allows... with
  // f_z <= 0: push the vertical equality beyond what the contacts can give
  std::mt19937_64 rng(7);
  p = RandomWbicQp(rng, 2);
  p.xu.setConstant(p.num_vars(), 0.0);
  p.xl.setConstant(p.num_vars(), 0.0);
  EXPECT_EQ(s.Solve(p, &r), QpStatus::kPrimalInfeasible);
  EXPECT_TRUE(r.x.allFinite());
}

TEST(QpContractTest, DegenerateAndRedundantConstraints) {
  DualActiveSetSolver s;
  AlglibDenseIpmSolver ref;
  QpResult r, rr;
  // the same row three times, a multiple of it, and a redundant equality pair
  QpProblem p = Box2d();
  p.A.resize(6, 2);
  p.A << 1, 1, 1, 1, 1, 1, 2, 2, 1, -1, 2, -2;
  p.lb.resize(6);
  p.ub.resize(6);
  p.lb << -kInf, -kInf, -kInf, -kInf, 0.5, 1.0;
  p.ub << 2, 2, 2, 4, 0.5, 1.0;
  ASSERT_EQ(s.Solve(p, &r), QpStatus::kOptimal) << r.message;
  ASSERT_EQ(ref.Solve(p, &rr), QpStatus::kOptimal) << rr.message;
  EXPECT_NEAR(r.objective, rr.objective, 1e-7);
  EXPECT_NEAR(r.x[0] - r.x[1], 0.5, 1e-12);
  EXPECT_NEAR(r.x[0] + r.x[1], 2.0, 1e-12);
  EXPECT_LT(r.dual_residual, 1e-10);
  // a degenerate vertex: more active constraints than variables
  p = Box2d();
  p.g << -5.0, -5.0;
  p.A.resize(3, 2);
  p.A << 1, 0, 0, 1, 1, 1;
  p.lb.setConstant(3, -kInf);
  p.ub.resize(3);
  p.ub << 1, 1, 2;
  ASSERT_EQ(s.Solve(p, &r), QpStatus::kOptimal) << r.message;
  EXPECT_NEAR(r.x[0], 1.0, 1e-12);
  EXPECT_NEAR(r.x[1], 1.0, 1e-12);
  EXPECT_LT(r.dual_residual, 1e-10);
  // a zero row whose bounds hold
  p = Box2d();
  p.A.setZero(1, 2);
  p.lb.setConstant(1, -1.0);
  p.ub.setConstant(1, 1.0);
  ASSERT_EQ(s.Solve(p, &r), QpStatus::kOptimal);
  EXPECT_NEAR(r.x[0], 3.0, 1e-14);
}

TEST(QpContractTest, SemidefiniteAndUnbounded) {
  DualActiveSetSolver s;
  QpResult r;
  // H = diag(1, 0): x2 is driven to its bound 2
  QpProblem p = Box2d();
  p.H(1, 1) = 0.0;
  p.xu[1] = 2.0;
  ASSERT_EQ(s.Solve(p, &r), QpStatus::kOptimal) << r.message;
  EXPECT_NEAR(r.x[0], 3.0, 1e-9);
  EXPECT_NEAR(r.x[1], 2.0, 1e-9);
  // without the bound it is unbounded below
  p.xu[1] = kInf;
  EXPECT_EQ(s.Solve(p, &r), QpStatus::kDualInfeasible);
  // an LP, unbounded along x1 >= 0
  p = Box2d();
  p.H.setZero();
  p.g << -1.0, 0.0;
  p.xl.setZero();
  p.xu << kInf, 1.0;
  EXPECT_EQ(s.Solve(p, &r), QpStatus::kDualInfeasible);
}

TEST(QpContractTest, InvalidInput) {
  DualActiveSetSolver s;
  QpResult r;
  QpProblem p = Box2d();
  p.H(0, 0) = std::nan("");
  EXPECT_EQ(s.Solve(p, &r), QpStatus::kInvalidInput);
  EXPECT_NE(r.message.find("NaN"), std::string::npos);
  p = Box2d();
  p.g.resize(3);
  EXPECT_EQ(s.Solve(p, &r), QpStatus::kInvalidInput);
  p = Box2d();
  p.H << 1, 0, 0, -1;  // indefinite
  EXPECT_EQ(s.Solve(p, &r), QpStatus::kInvalidInput);
  EXPECT_NE(r.message.find("semidefinite"), std::string::npos);
  p = Box2d();
  p.H(0, 1) = 0.5;  // not symmetric
  EXPECT_EQ(s.Solve(p, &r), QpStatus::kInvalidInput);
  p = Box2d();
  p.xl[1] = std::nan("");
  EXPECT_EQ(s.Solve(p, &r), QpStatus::kInvalidInput);
}

TEST(QpContractTest, ReusedWorkspaceGivesTheSameAnswers) {
  std::mt19937_64 rng(9);
  DualActiveSetSolver reused;
  for (int i = 0; i < 50; ++i) {
    MpcShape shape;
    shape.horizon = 1 + i % 3;
    const QpProblem p = RandomMpcQp(rng, shape);
    QpResult a, b;
    DualActiveSetSolver fresh;
    ASSERT_EQ(reused.Solve(p, &a), QpStatus::kOptimal);
    ASSERT_EQ(fresh.Solve(p, &b), QpStatus::kOptimal);
    EXPECT_EQ(a.x, b.x);
  }
}

}  // namespace
}  // namespace mmc::qp
