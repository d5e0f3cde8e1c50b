// Closed-loop stand-up on the full MuJoCo model.
#include <gtest/gtest.h>

#include "common/resources.h"
#include "experiment/runner.h"
#include "support/mini_cheetah_fk.h"
#include "support/test_dir.h"

namespace mmc::experiment {
namespace {

Scenario StandUpScenario(double front_scale) {
  Scenario s = LoadScenario(DataPath("experiments/stand_up.yaml"),
                            {"load.front_leg_mass_scale=" + std::to_string(front_scale)});
  return s;
}

TEST(StandUpTest, StandsAtTheKinematicHeightAndLevel) {
  const RunResult r = RunScenario(StandUpScenario(1.0), "");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  // standing value: closed-form foot depth at the stand posture plus the foot radius
  const double stand_height = -support::FootPositionInAbad(0, Vec3(0, -0.8, 1.6)).z() + 0.015;
  EXPECT_NEAR(r.final_state.p_WB.z(), stand_height, 0.01);
  EXPECT_LT(std::abs(r.final_state.rpy.x()) * kDegPerRad, 0.5);
  EXPECT_LT(std::abs(r.final_state.rpy.y()) * kDegPerRad, 0.5);
  // it started lying on its folded legs, well below that, and rose to it
  EXPECT_LT(r.initial_state.p_WB.z(), 0.12);
  EXPECT_GT(r.steady.height_m.mean(), 0.27);
}

TEST(StandUpTest, FrontLoadTipsTheNoseDown) {
  const RunResult nominal = RunScenario(StandUpScenario(1.0), "");
  const RunResult loaded = RunScenario(StandUpScenario(2.0), "");
  ASSERT_EQ(loaded.status, RunStatus::kCompleted) << loaded.fall_reason;
  EXPECT_GT(loaded.steady.attitude.pitch().mean(), nominal.steady.attitude.pitch().mean() + 0.1);
  EXPECT_GT(loaded.steady.attitude.pitch().mean(), 0.0);
}

TEST(StandUpTest, FallIsDetectedAndEndsTheRun) {
  // no torque: the robot collapses and the run must stop as fell
  Scenario s = StandUpScenario(1.0);
  s.controller = ControllerType::kPassive;
  s.initial.p_WB_m = {0, 0, 0.32};
  s.initial.leg_q_rad = {0, -0.8, 1.6};
  s.safety.arm_after_s = 0;
  const RunResult r = RunScenario(s, "");
  EXPECT_EQ(r.status, RunStatus::kFell);
  EXPECT_NE(r.fall_reason.find("height"), std::string::npos) << r.fall_reason;
  EXPECT_LT(r.end_time_s, s.duration_s);
}

TEST(ScenarioTest, ErrorsNameFileAndField) {
  const std::string path = mmc::DataPath("experiments/stand_up.yaml");
  auto error = [&](const std::vector<std::string>& overrides) -> std::string {
    try {
      LoadScenario(path, overrides);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error({"load.front_leg_mass_scal=2"}).find("unknown key 'load.front_leg_mass_scal'"),
            std::string::npos);
  EXPECT_NE(error({"load.front_leg_mass_scale=.nan"}).find("stand_up.yaml: field 'load.front_leg_mass_scale' is nan"),
            std::string::npos);
  EXPECT_NE(error({"plant.physics_dt_s=1"}).find("[1e-05, 0.005]"), std::string::npos);
  EXPECT_NE(error({"robot=missing.yaml"}).find("no such file"), std::string::npos);
  EXPECT_NE(error({"controller=mpc"}).find("allowed values"), std::string::npos);
}

TEST(ScenarioTest, ResolvedScenarioReloadsToTheSameValues) {
  Scenario s = StandUpScenario(2.0);
  s.terrain.slope_deg = 9.5;
  const mmc::testing::TestDir dir;
  const std::string path = dir / "resolved.yaml";
  SaveScenario(s, path);
  const Scenario back = LoadScenario(path, {});
  EXPECT_EQ(back.robot, s.robot);
  EXPECT_DOUBLE_EQ(back.load.front_leg_mass_scale, 2.0);
  EXPECT_DOUBLE_EQ(back.terrain.slope_deg, 9.5);
  EXPECT_EQ(back.initial.leg_q_rad, s.initial.leg_q_rad);
  EXPECT_EQ(back.seed, s.seed);
}

}  // namespace
}  // namespace mmc::experiment
