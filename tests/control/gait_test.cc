#include "control/gait/gait.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mmc::control {
namespace {

TEST(GaitTest, TrotPairsAlternate) {
  GaitScheduler g(NamedGait(GaitType::kTrot));
  for (double t = 0.0; t < 1.0; t += 0.0137) {
    const LegPhase fr = g.Phase(kFR, t), fl = g.Phase(kFL, t), hr = g.Phase(kHR, t), hl = g.Phase(kHL, t);
    EXPECT_EQ(fr.stance, hl.stance);
    EXPECT_EQ(fl.stance, hr.stance);
    EXPECT_NE(fr.stance, fl.stance);
    EXPECT_NEAR(fr.phase, hl.phase, 1e-12);
  }
  const LegPhase p = g.Phase(kFR, 0.065);  // half-way through FR's stance
  EXPECT_TRUE(p.stance);
  EXPECT_NEAR(p.phase, 0.5, 1e-12);
  EXPECT_NEAR(p.remaining_s, 0.065, 1e-12);
  EXPECT_NEAR(p.stance_duration_s, 0.13, 1e-12);
  const LegPhase s = g.Phase(kFR, 0.13 + 0.0325);  // a quarter into its swing
  EXPECT_FALSE(s.stance);
  EXPECT_NEAR(s.phase, 0.25, 1e-12);
}

TEST(GaitTest, CyclePhaseIsTimeOverThePeriodInStanceAndSwing) {
  Gait gait = NamedGait(GaitType::kTrot);
  gait.duty = {0.3, 0.3, 0.3, 0.3};  // unequal stance and swing
  GaitScheduler g(gait);
  for (const double t : {0.0, 0.05, 0.077, 0.1, 0.2, 0.259, 0.3, 0.5}) {
    const double want = t / 0.26 - std::floor(t / 0.26);
    EXPECT_NEAR(g.PhaseAt(t).CyclePhase(), want, 1e-9) << t;
  }
  // a stand is all stance, on the same clock
  EXPECT_NEAR(GaitScheduler(NamedGait(GaitType::kStand)).PhaseAt(0.7).CyclePhase(), 0.7 / 0.26 - 2.0, 1e-9);
}

TEST(GaitTest, ContactScheduleSamplesMidStep) {
  GaitScheduler g(NamedGait(GaitType::kTrot));
  std::array<std::array<bool, kNumLegs>, 10> plan;
  // an MPC on a phase boundary: step 0 is [0.13, 0.156), where FR swings
  g.ContactSchedule<10>(0.13, 0.026, 10, &plan);
  for (int k = 0; k < 5; ++k) EXPECT_FALSE(plan[k][kFR]) << k;
  for (int k = 5; k < 10; ++k) EXPECT_TRUE(plan[k][kFR]) << k;
  // the same a rounding error earlier
  g.ContactSchedule<10>(0.13 - 1e-12, 0.026, 10, &plan);
  EXPECT_FALSE(plan[0][kFR]);
}

TEST(GaitTest, NamedGaitsAndValidation) {
  EXPECT_TRUE(GaitScheduler(NamedGait(GaitType::kStand)).Phase(kHL, 0.77).stance);
  const Gait pace = NamedGait(GaitType::kPace);
  EXPECT_EQ(pace.offset[kFR], pace.offset[kHR]);
  const Gait bound = NamedGait(GaitType::kBound);
  EXPECT_EQ(bound.offset[kFR], bound.offset[kFL]);
  // a gait's name in a file: one of the named gaits, or an error listing them
  EXPECT_EQ(ValueOf("bound", kGaitTypeNames, "gait"), GaitType::kBound);
  EXPECT_THROW(ValueOf("gallop", kGaitTypeNames, "gait"), ConfigError);
  Gait bad = NamedGait(GaitType::kTrot);
  bad.offset[2] = 1.0;
  EXPECT_THROW(ValidateGait(bad, "test"), ConfigError);
  bad = NamedGait(GaitType::kTrot);
  bad.period_s = std::nan("");
  EXPECT_THROW(ValidateGait(bad, "test"), ConfigError);
}

}  // namespace
}  // namespace mmc::control
