// A solve of a fixed-size problem allocates nothing once the workspace exists.
#include <gtest/gtest.h>

#include "qp/dual_active_set.h"
#include "support/random_qp.h"
#include "support/alloc_counter.h"

namespace mmc::qp {
namespace {

TEST(QpNoAllocTest, RepeatedSolvesDoNotAllocate) {
  std::mt19937_64 rng(3);
  testing::MpcShape shape;
  shape.eliminate_swing = true;
  std::vector<QpProblem> problems;
  for (int i = 0; i < 20; ++i) problems.push_back(testing::RandomMpcQp(rng, shape));
  // every trot problem at horizon 10 has the same size once swing feet are dropped
  for (const QpProblem& p : problems) ASSERT_EQ(p.num_vars(), problems[0].num_vars());
  DualActiveSetSolver solver;
  QpResult r;
  ASSERT_EQ(solver.Solve(problems[0], &r), QpStatus::kOptimal);
  const long before = mmc::testing::AllocationCount();
  int iterations = 0;
  for (const QpProblem& p : problems) {
    ASSERT_EQ(solver.Solve(p, &r), QpStatus::kOptimal);
    iterations += r.iterations;
  }
  EXPECT_EQ(mmc::testing::AllocationCount() - before, 0);
  EXPECT_GT(iterations, 20);  // constraints were added and dropped, not just unconstrained
}

}  // namespace
}  // namespace mmc::qp
