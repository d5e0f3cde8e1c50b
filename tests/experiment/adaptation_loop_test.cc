// The recommended never-ending map (the profile never_ending) following a load step in the
// loop, and leaving the unloaded robot alone: the adaptation study's targets that it
// meets, short enough for CI.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/resources.h"
#include "experiment/runner.h"

namespace mmc::experiment {
namespace {

RunResult RunStep(std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(), "profile=never_ending");
  const RunResult r = RunScenario(LoadScenario(DataPath("experiments/loads/load_step_in_place.yaml"), overrides), "");
  EXPECT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  return r;
}

std::vector<std::string> Seed(int seed) {
  return {"seed=" + std::to_string(seed), "motor_map.map.seed=" + std::to_string(seed)};
}

TEST(AdaptationLoopTest, FromAnEmptyMapTheAttachSettlesWithinTheTarget) {
  // front legs x2.2 at 8 s, trotting in place, the map learning from nothing; 10 seeds
  // measured 0.45 to 2.29 s, median 1.11 s (the paper's rule: 1.21 s to never, 3 of 10)
  std::vector<double> settle;
  for (int seed = 1; seed <= 10; ++seed) {
    std::vector<std::string> o = Seed(seed);
    o.insert(o.end(), {"duration_s=14", "load_events=[{t_s: 8, load: {front_leg_mass_scale: 2.2}}]"});
    const RunResult r = RunStep(o);
    ASSERT_EQ(r.load_responses.size(), 1u);
    const double s = r.load_responses[0].settle_s;
    settle.push_back(std::isnan(s) ? INFINITY : s);
  }
  std::sort(settle.begin(), settle.end());
  const double median = 0.5 * (settle[4] + settle[5]);
  EXPECT_LE(median, 2.0) << "median settle over 10 seeds, s";
  EXPECT_LE(settle.back(), 4.0) << "worst settle over 10 seeds, s";
}

TEST(AdaptationLoopTest, OnTheUnloadedRobotItIsNeverWorseThanNoMap) {
  // 60 s with no load, measured from 4 s: MPC-WBIC alone 0.34 deg; the map learning all
  // along 0.08 to 0.09 deg over these seeds (the paper's rule 0.42 ± 0.17 over 10)
  const std::vector<std::string> none = {"duration_s=64", "load_events=[]"};
  std::vector<std::string> off = none;
  off.push_back("motor_map.mode=off");
  const double alone = RunStep(off).steady.attitude.rms_attitude();
  EXPECT_GT(alone, 0.2);
  for (int seed = 1; seed <= 3; ++seed) {
    std::vector<std::string> o = Seed(seed);
    o.insert(o.end(), none.begin(), none.end());
    const double rms = RunStep(o).steady.attitude.rms_attitude();
    EXPECT_LE(rms, alone + 0.05) << "seed " << seed << ": RMS attitude error, deg";
    EXPECT_LT(rms, 0.25) << "seed " << seed;
  }
}

}  // namespace
}  // namespace mmc::experiment
