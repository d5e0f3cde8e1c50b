// The two profiles: how a profile file sits under a scenario, and that the paper's
// method has 12 independent outputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/resources.h"
#include "compensators/motor_map/attitude_motor_map.h"
#include "experiment/scenario.h"
#include "support/test_dir.h"

namespace mmc::experiment {
namespace {

Scenario Load(std::vector<std::string> overrides) {
  return LoadScenario(DataPath("experiments/paper/learn_in_place.yaml"), overrides);
}

TEST(ProfileTest, AProfileSitsUnderTheScenarioAndTheOverrides) {
  const Scenario paper = Load({"profile=paper"});
  EXPECT_EQ(paper.locomotion.mpc.weights[1], 0.25);
  EXPECT_FALSE(paper.compensators.get<compensators::AttitudeMotorMapParams>().mirror_symmetric);
  EXPECT_EQ(paper.compensators.get<compensators::AttitudeMotorMapParams>().map.alpha, (std::vector<double>{1, 1, 5}));
  // the scenario's own fields survive the merge, and --set wins over the profile
  EXPECT_EQ(paper.load.front_leg_mass_scale, 2.0);
  EXPECT_EQ(paper.compensators.get<compensators::AttitudeMotorMapParams>().mode, compensators::MapMode::kLearn);
  const Scenario set = Load({"profile=paper", "motor_map.mirror_symmetric=true"});
  EXPECT_TRUE(set.compensators.get<compensators::AttitudeMotorMapParams>().mirror_symmetric);
  EXPECT_EQ(set.locomotion.mpc.weights[1], 0.25);
  const Scenario tuned = Load({"profile=tuned"});
  EXPECT_EQ(tuned.locomotion.mpc.weights[1], 3.0);
  EXPECT_TRUE(tuned.compensators.get<compensators::AttitudeMotorMapParams>().mirror_symmetric);
}

TEST(ProfileTest, AProfileBuildsOnTheProfileItNames) {
  const Scenario s = Load({"profile=never_ending"});
  const auto& mm = s.compensators.get<compensators::AttitudeMotorMapParams>();
  // its own fields, the tuned profile's under them, and the scenario's over both
  EXPECT_EQ(mm.map.explore_ref_reward, 1.0);
  EXPECT_EQ(mm.map.floor_radius, 8.0);
  EXPECT_EQ(s.locomotion.mpc.weights[1], 3.0);
  EXPECT_TRUE(mm.mirror_symmetric);
  EXPECT_EQ(mm.mode, compensators::MapMode::kLearn);
}

TEST(ProfileTest, ProfilesThatNameEachOtherAreACycle) {
  // a data folder of the test's own: the shipped models and two profiles that name each other
  namespace fs = std::filesystem;
  const std::string scenario = DataPath("experiments/paper/learn_in_place.yaml");
  testing::TestDir data;
  fs::create_directories(data / "experiments/profiles");
  fs::create_directory_symlink(DataPath("models"), data / "models");
  std::ofstream(data / "experiments/profiles/a.yaml") << "profile: b\n";
  std::ofstream(data / "experiments/profiles/b.yaml") << "profile: a\n";
  const std::string shipped = DataDir();
  setenv("CHEETAH_MMC_DATA", data.path().c_str(), 1);
  std::string m;
  try {
    LoadScenario(scenario, {"profile=a"});
  } catch (const ConfigError& e) {
    m = e.what();
  }
  setenv("CHEETAH_MMC_DATA", shipped.c_str(), 1);
  EXPECT_NE(m.find("profiles/b.yaml: field 'profile': the profiles name each other in a cycle (a -> b -> a)"),
            std::string::npos)
      << m;
}

TEST(ProfileTest, AnUnknownProfileNamesTheOnesThatExist) {
  try {
    Load({"profile=papr"});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("learn_in_place.yaml: field 'profile': no profile 'papr'"), std::string::npos) << m;
    EXPECT_NE(m.find("allowed: never_ending, never_ending_mit, paper, tuned"), std::string::npos) << m;
  }
}

TEST(ProfileTest, APathOrAnOverlongNameIsNoProfile) {
  for (const std::string& name : {std::string("../profiles/paper"), std::string(300, 'p')}) {
    try {
      Load({"profile=" + name});
      FAIL() << "no error for " << name;
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("field 'profile': no profile '" + name + "'"), std::string::npos) << m;
    }
  }
}

TEST(ProfileTest, ThePaperProfileLearnsTwelveIndependentOutputs) {
  const Scenario s = Load({"profile=paper"});
  compensators::AttitudeMotorMap mm(s.compensators.get<compensators::AttitudeMotorMapParams>());
  RobotState state;
  control::CompensatorOutput out;
  double max_y = 0.0, max_lr_z = 0.0, max_lr_x = 0.0;
  for (int i = 0; i < 200; ++i) {
    state.time_s = 2.0 + 0.01 * i;
    state.rpy.y() = 0.03 * std::sin(0.1 * i);
    state.w_B.y() = 0.3 * std::cos(0.1 * i);
    mm.Update(state, {}, &out);
    for (const auto& [right, left] : {std::pair{kFR, kFL}, std::pair{kHR, kHL}}) {
      max_y = std::max({max_y, std::abs(out.f_B[right].y()), std::abs(out.f_B[left].y())});
      max_lr_z = std::max(max_lr_z, std::abs(out.f_B[right].z() - out.f_B[left].z()));
      max_lr_x = std::max(max_lr_x, std::abs(out.f_B[right].x() - out.f_B[left].x()));
    }
  }
  // exploration of (1, 1, 5) N per leg, drawn per component: lateral forces, and left and
  // right legs that differ (the tuned profile's mirroring makes both differences zero)
  EXPECT_GT(max_y, 1.0);
  EXPECT_GT(max_lr_x, 1.0);
  EXPECT_GT(max_lr_z, 5.0);
  compensators::AttitudeMotorMap tuned(Load({"profile=tuned"}).compensators.get<compensators::AttitudeMotorMapParams>());
  tuned.Update(state, {}, &out);
  EXPECT_EQ(out.f_B[kFR].z(), out.f_B[kFL].z());
  EXPECT_EQ(out.f_B[kFR].y(), -out.f_B[kFL].y());
}

}  // namespace
}  // namespace mmc::experiment
