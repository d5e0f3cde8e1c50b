#include "common/clock.h"

#include <gtest/gtest.h>

#include <vector>

#include "common/config.h"

namespace mmc {
namespace {

TEST(ClockTest, EachRateIsDueAtItsPeriod) {
  Clock clock(0.0005);
  const Rate fast("fast", 0.0005, 0.0005), wbic("wbic", 0.002, 0.0005), mpc("mpc", 0.026, 0.0005);
  int n_fast = 0, n_wbic = 0;
  std::vector<double> mpc_times;
  for (int i = 0; i < 2000; ++i, clock.Advance()) {  // 1 s
    const Tick now = clock.Now();
    n_fast += now.Due(fast);
    n_wbic += now.Due(wbic);
    if (now.Due(mpc)) mpc_times.push_back(now.time_s);
  }
  EXPECT_EQ(n_fast, 2000);
  EXPECT_EQ(n_wbic, 500);
  ASSERT_EQ(mpc_times.size(), 39u);  // ticks 0, 52, ..., 1976
  EXPECT_NEAR(mpc_times[1], 0.026, 1e-12);
  EXPECT_EQ(mpc.period_ticks(), 52);
}

TEST(ClockTest, TimeIsExactlyStepsTimesTheStep) {
  Clock clock(0.0001);
  for (int i = 0; i < 123456; ++i) clock.Advance();
  EXPECT_EQ(clock.Now().time_s, 123456 * 0.0001);
}

TEST(ClockTest, RejectsPeriodsThatAreNotWholeSteps) {
  EXPECT_THROW(Rate("odd", 0.0007, 0.0005), ConfigError);
  EXPECT_THROW(Rate("tiny", 0.0001, 0.0005), ConfigError);
  EXPECT_NO_THROW(Rate("mpc", 0.026, 0.0001));
  try {
    Rate("motor_map.deploy_period_s", 0.0003, 0.0005);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("motor_map.deploy_period_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace mmc
