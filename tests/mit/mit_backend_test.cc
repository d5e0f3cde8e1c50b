// MIT's Cheetah-Software controller on our plant, through MMC_Controller (a build with
// MMC_CHEETAH_SOFTWARE=ON): it stands up, trots and walks at the commanded speed, the motor
// map learns beside it through the hook alone, and what needs our controller is refused.
// Then both controllers on MIT's simulator dynamics (plant.engine: mit).
// The backend runs once per process: ctest runs each test in its own, and a test of two
// runs starts them through the CLI.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <fstream>

#include <nlohmann/json.hpp>

#include "common/resources.h"
#include "experiment/closed_loop.h"
#include "experiment/runner.h"
#include "support/shell.h"
#include "support/test_dir.h"

namespace mmc::experiment {
namespace {

Scenario Mit(const std::string& file, std::vector<std::string> overrides) {
  return LoadScenario(DataPath("experiments/mit/" + file), overrides);
}

TEST(MitBackendTest, MitsControllerStandsUpAndTrotsInPlace) {
  const RunResult r = RunScenario(Mit("trot_in_place.yaml", {"duration_s=14"}), "");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  // measured over [10, 14) s: mean pitch -0.07 deg, roll sd 0.80 deg, vx -0.02 m/s,
  // torso 0.31 m up
  EXPECT_LT(std::abs(r.steady.attitude.pitch().mean()), 0.2);
  EXPECT_LT(r.steady.attitude.roll().stddev(), 2.0);
  EXPECT_LT(std::abs(r.steady.vx_mps.mean()), 0.06);
  EXPECT_GT(r.steady.height_m.mean(), 0.25);
}

TEST(MitBackendTest, WalksAtTheCommandedSpeed) {
  const RunResult r = RunScenario(
      Mit("walk_1mps.yaml", {"duration_s=18", "log.metrics_start_s=12", "load.front_leg_mass_scale=1",
                             "motor_map.mode=off"}),
      "");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  // measured: 1.04 m/s for 1 commanded, mean pitch 0.43 deg
  EXPECT_NEAR(r.steady.vx_mps.mean(), 1.0, 0.1);
  EXPECT_LT(std::abs(r.steady.attitude.pitch().mean()), 1.0);
}

// A run through the CLI in a process of its own; its summary.
nlohmann::json RunCli(const std::string& scenario, const std::string& sets, const std::string& out) {
  std::filesystem::remove_all(out);
  const auto o = mmc::testing::RunShell(std::string(MMC_CLI) + " run " + DataPath("experiments/mit/" + scenario) +
                                        " " + sets + " --quiet --out " + out);
  EXPECT_EQ(o.code, 0) << o.text;
  std::ifstream f(out + "/summary.json");
  return nlohmann::json::parse(f);
}

TEST(MitBackendTest, TheMapLearnsBesideItThroughTheHookAlone) {
  // the pitch map (this project's defaults) learns for 20 s in place with the front legs'
  // mass doubled, then is deployed at MIT's 2 ms tick: off for [6.5, 15) s, on for [15, 22) s
  const mmc::testing::TestDir test_dir;
  const std::string& dir = test_dir.path();
  const auto learn = RunCli("learn_in_place.yaml",
                            "--set duration_s=30 --set log.metrics_start_s=25",
                            dir + "/learn");
  ASSERT_EQ(learn["status"], "completed");
  const auto r = RunCli("test_in_place.yaml",
                        "--set duration_s=22 --set motor_map.toggle_times_s=[15] --set motor_map.load_file=" + dir +
                            "/learn/map.bin",
                        dir + "/test");
  ASSERT_EQ(r["status"], "completed");
  const auto& w = r["windows"];
  const double off = w[0]["mean_pitch_deg"], on = w[1]["mean_pitch_deg"];
  // measured: MIT's stack alone leans 6.38 deg (roll sd 1.69), with the map 1.53 deg (0.76)
  EXPECT_GT(off, 4.0);
  EXPECT_LT(std::abs(on), 0.5 * off) << "off " << off << " on " << on;
  EXPECT_LT(w[1]["std_roll_deg"].get<double>(), 1.5 * w[0]["std_roll_deg"].get<double>());
}

TEST(MitBackendTest, ASecondRunInTheSameProcessIsRefused) {
  ClosedLoop first(Mit("trot_in_place.yaml", {}));
  try {
    ClosedLoop second(Mit("trot_in_place.yaml", {}));
    FAIL() << "a second mit backend was built";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("the mit backend runs once per process"), std::string::npos) << e.what();
  }
}

TEST(MitBackendTest, CompensatorsThatNeedOurControllersInsidesAreRefused) {
  for (const auto& [set, field] : {std::pair{"attitude_pi.enabled=true", "attitude_pi.enabled"},
                                   std::pair{"l1_adaptive.enabled=true", "l1_adaptive.enabled"}}) {
    try {
      ClosedLoop sim(Mit("trot_in_place.yaml", {set}));
      ADD_FAILURE() << set << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("field '" + std::string(field) + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("per-leg forces only"), std::string::npos) << e.what();
    }
  }
}

// MIT's simulator dynamics as the plant (plant.engine: mit), under each controller.
TEST(MitPlantLoopTest, OurControllerTrotsOnMitsPlant) {
  const RunResult r = RunScenario(
      LoadScenario(DataPath("experiments/trot_in_place.yaml"), {"plant.engine=mit", "duration_s=10"}), "");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  // measured over [5, 10) s: mean pitch 0.09 deg, roll sd 0.03 deg, torso 0.275 m up
  EXPECT_LT(std::abs(r.steady.attitude.pitch().mean()), 0.3);
  EXPECT_LT(r.steady.attitude.roll().stddev(), 0.1);
  EXPECT_GT(r.steady.height_m.mean(), 0.24);
}

TEST(MitPlantLoopTest, MitsControllerWalksOnMitsPlantAtTheCommandedSpeed) {
  const RunResult r = RunScenario(
      Mit("walk_1mps.yaml", {"plant.engine=mit", "duration_s=18", "log.metrics_start_s=12",
                             "load.front_leg_mass_scale=1", "motor_map.mode=off"}),
      "");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  // measured: 1.01 m/s for 1 commanded, mean pitch 0.29 deg, roll sd 0.92 deg
  EXPECT_NEAR(r.steady.vx_mps.mean(), 1.0, 0.05);
  EXPECT_LT(std::abs(r.steady.attitude.pitch().mean()), 1.0);
  EXPECT_LT(r.steady.attitude.roll().stddev(), 3.0);
}

TEST(MitPlantLoopTest, TheSameScenarioGivesTheSameSummary) {
  // MIT's controller on MIT's plant with its IMU's noise, front legs x2, twice
  const mmc::testing::TestDir test_dir;
  const std::string sets = "--set plant.engine=mit --set duration_s=13 --set load.front_leg_mass_scale=2";
  nlohmann::json a = RunCli("trot_in_place.yaml", sets, test_dir.path() + "/a");
  nlohmann::json b = RunCli("trot_in_place.yaml", sets, test_dir.path() + "/b");
  ASSERT_EQ(a["status"], "completed");
  for (auto* j : {&a, &b}) {
    j->erase("wall_time_s");
    j->erase("real_time_factor");
  }
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_GT(a["steady"]["mean_pitch_deg"].get<double>(), 3.0);  // it leans: the load reached the plant
}

}  // namespace
}  // namespace mmc::experiment
