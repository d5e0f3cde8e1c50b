// Several closed loops in one process share nothing: interleaved, each runs exactly as
// it does alone.
#include "experiment/closed_loop.h"

#include <gtest/gtest.h>

#include "common/resources.h"

namespace mmc::experiment {
namespace {

Scenario Walk(const std::string& load) {
  return LoadScenario(DataPath("experiments/walk_1mps.yaml"),
                      {"duration_s=2", "load.front_leg_mass_scale=" + load});
}

TEST(ClosedLoopTest, TwoLoopsSideBySideRunAsTheyDoAlone) {
  ClosedLoop alone(Walk("1"));
  for (int i = 0; i < 2000; ++i) alone.Step();
  ClosedLoop a(Walk("1")), b(Walk("2"));
  for (int i = 0; i < 2000; ++i) {
    a.Step();
    b.Step();
  }
  EXPECT_EQ(a.truth().p_WB, alone.truth().p_WB);
  EXPECT_EQ(a.truth().q, alone.truth().q);
  EXPECT_NE(b.truth().p_WB, alone.truth().p_WB);  // and the other one did run
  EXPECT_EQ(a.time_s(), 1.0);
}

}  // namespace
}  // namespace mmc::experiment
