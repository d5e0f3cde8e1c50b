// A second quadruped of our own (longer legs, 11 kg, wider, other names and joint axes)
// trots under the same stack with nothing but its MJCF and robot YAML.
#include <gtest/gtest.h>

#include "common/resources.h"
#include "experiment/runner.h"

namespace mmc::experiment {
namespace {

RunResult Trot(double vx) {
  return RunScenario(LoadScenario(DataPath("experiments/test_quadruped/trot.yaml"),
                                  {"locomotion.command.vx_mps=" + std::to_string(vx)}),
                     "");
}

TEST(SecondRobotTest, TrotsInPlaceFor20s) {
  const RunResult r = Trot(0.0);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  EXPECT_EQ(r.end_time_s, 20.0);
  // measured: height 0.349 m (its robot YAML asks 0.35), pitch 0.31 deg, drift 0.7 mm
  EXPECT_NEAR(r.steady.height_m.mean(), 0.35, 0.005);
  EXPECT_LT(std::abs(r.steady.attitude.pitch().mean()), 0.9);
  EXPECT_LT(std::abs(r.steady.attitude.roll().mean()), 0.005);  // measured 0.0013
  EXPECT_LT((r.steady.p_end - r.steady.p_start).head<2>().norm(), 0.002);
}

TEST(SecondRobotTest, WalksAtHalfAMetrePerSecond) {
  const RunResult r = Trot(0.5);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  // measured: 0.4999 m/s, pitch 1.26 deg nose-down
  EXPECT_NEAR(r.steady.vx_mps.mean(), 0.5, 0.005);
  EXPECT_LT(std::abs(r.steady.attitude.pitch().mean()), 3.0);
  EXPECT_LT(std::abs(r.steady.vy_mps.mean()), 0.001);  // measured 4e-5
}

}  // namespace
}  // namespace mmc::experiment
