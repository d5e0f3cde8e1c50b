#include "sim/scheduler.h"

#include <gtest/gtest.h>

#include "common/config.h"

namespace mmc::sim {
namespace {

TEST(SchedulerTest, RunsEachTaskAtItsRate) {
  MultiRateLoop loop(0.0005);
  int fast = 0, wbic = 0, mpc = 0;
  std::vector<double> mpc_times;
  loop.AddTask("fast", 0.0005, [&](double) { ++fast; });
  loop.AddTask("wbic", 0.002, [&](double) { ++wbic; });
  loop.AddTask("mpc", 0.026, [&](double t) {
    ++mpc;
    mpc_times.push_back(t);
  });
  for (int i = 0; i < 2000; ++i) loop.RunDue();  // 1 s
  EXPECT_EQ(fast, 2000);
  EXPECT_EQ(wbic, 500);
  EXPECT_EQ(mpc, 39);  // ticks 0, 52, ..., 1976
  EXPECT_NEAR(mpc_times[1], 0.026, 1e-12);
}

TEST(SchedulerTest, TasksRunInTheOrderAdded) {
  MultiRateLoop loop(0.001);
  std::string order;
  loop.AddTask("a", 0.002, [&](double) { order += "a"; });
  loop.AddTask("b", 0.001, [&](double) { order += "b"; });
  for (int i = 0; i < 3; ++i) loop.RunDue();
  EXPECT_EQ(order, "abbab");
}

TEST(SchedulerTest, RejectsPeriodsThatAreNotWholeSteps) {
  MultiRateLoop loop(0.0005);
  EXPECT_THROW(loop.AddTask("odd", 0.0007, [](double) {}), ConfigError);
  EXPECT_THROW(loop.AddTask("tiny", 0.0001, [](double) {}), ConfigError);
  MultiRateLoop fine(0.0001);
  EXPECT_NO_THROW(fine.AddTask("mpc", 0.026, [](double) {}));
}

}  // namespace
}  // namespace mmc::sim
