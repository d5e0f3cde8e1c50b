// The motor map in the loop on the loaded Mini Cheetah, short enough for CI.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/resources.h"
#include "experiment/closed_loop.h"
#include "experiment/runner.h"
#include "support/test_dir.h"

namespace mmc::experiment {
namespace {

// A figure of on/off window k of the map's summary.
double Window(const RunResult& r, int k, const char* key) {
  return r.compensators.at("windows").at(k).at(key).get<double>();
}

Scenario Load(const std::string& file, std::vector<std::string> overrides) {
  return LoadScenario(DataPath("experiments/paper/" + file), overrides);
}

// Learns for `learn_s` after 2 s of trot with the map off, saves the map into the run's
// folder `dir`, returns its path.
std::string LearnMap(const std::string& dir, double load, double learn_s, int seed = 1) {
  const RunResult r = RunScenario(
      Load("learn_in_place.yaml", {"duration_s=" + std::to_string(2.0 + learn_s),
                                   "log.metrics_start_s=" + std::to_string(learn_s),
                                   "load.front_leg_mass_scale=" + std::to_string(load),
                                   "log.period_s=1", "seed=" + std::to_string(seed),
                                   "motor_map.map.seed=" + std::to_string(seed)}),
      dir);
  EXPECT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  return dir + "/map.bin";
}

// The deployed map's run at the learning's physics step (0.5 ms), on for [5, 12) s.
RunResult Deploy(const std::string& map, double load, std::vector<std::string> extra = {}) {
  std::vector<std::string> o = {"plant.physics_dt_s=0.0005", "motor_map.deploy_period_s=0.0005",
                                "duration_s=12", "motor_map.toggle_times_s=[5.0]",
                                "load.front_leg_mass_scale=" + std::to_string(load),
                                "motor_map.load_file=" + map};
  o.insert(o.end(), extra.begin(), extra.end());
  return RunScenario(Load("test_in_place.yaml", o), "");
}

TEST(MotorMapLoopTest, ShortLearningHalvesTheLoadedPitchError) {
  const mmc::testing::TestDir dir;
  const std::string map = LearnMap(dir / "learn", 2.0, 20.0);
  const RunResult r = Deploy(map, 2.0);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  ASSERT_EQ(r.compensators.at("windows").size(), 2u);
  const double off = Window(r, 0, "mean_pitch_deg"), on = Window(r, 1, "mean_pitch_deg");
  EXPECT_GT(off, 2.0);  // the load's lean, map off
  EXPECT_LT(std::abs(on), 0.5 * std::abs(off)) << "off " << off << " on " << on;
  // and the recommended map does not rock the robot in roll (measured: roll sd 0.28 deg
  // off, 0.13 on; the map applied as the paper applies it rocks it several times more)
  const double sd_off = Window(r, 0, "std_roll_deg"), sd_on = Window(r, 1, "std_roll_deg");
  EXPECT_LT(sd_on, 1.5 * sd_off) << "roll sd: off " << sd_off << " on " << sd_on;
}

TEST(MotorMapLoopTest, DeployingAtTenKilohertzKeepsTheTrot) {
  const mmc::testing::TestDir dir;
  const std::string map = LearnMap(dir / "learn", 2.0, 20.0);
  // physics at 0.1 ms and the map looked up every step, switched on suddenly at 2 s
  const RunResult r = RunScenario(
      Load("test_in_place.yaml", {"duration_s=6", "motor_map.toggle_times_s=[2.0]",
                                  "log.window_settle_s=1.5", "motor_map.load_file=" + map}),
      "");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  EXPECT_EQ(r.wbic_failures, 0);
  EXPECT_EQ(r.mpc_failures, 0);
  EXPECT_LT(std::abs(Window(r, 1, "mean_pitch_deg")), std::abs(Window(r, 0, "mean_pitch_deg")));
  EXPECT_LT(std::abs(r.steady.attitude.roll().mean()), 1.0);
  EXPECT_LT(std::abs(Window(r, 1, "mean_vx_mps")), 0.05);  // still trotting in place
}

TEST(MotorMapLoopTest, OnTheNominalRobotTheMapDoesNotHurt) {
  // With nothing to cancel but the trot's own 0.33 deg lean, 60 s of learning leaves a
  // small, seed-dependent residual (seeds 1-3 measured 0.40, 0.28, -0.04 deg; 20 s gave
  // -0.80 to +0.93), never a lean of the size of the load's 3 deg.
  const mmc::testing::TestDir dir;
  for (int seed = 1; seed <= 3; ++seed) {
    const std::string map = LearnMap(dir / ("seed_" + std::to_string(seed)), 1.0, 60.0, seed);
    const RunResult r = Deploy(map, 1.0);
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
    const double off = Window(r, 0, "mean_pitch_deg"), on = Window(r, 1, "mean_pitch_deg");
    EXPECT_LT(std::abs(on), 0.5) << "seed " << seed << ": off " << off << " on " << on;
    EXPECT_LT(std::abs(on) - std::abs(off), 0.2) << "seed " << seed << ": off " << off << " on " << on;
  }
}

TEST(MotorMapLoopTest, ASavedMapReloadsToIdenticalBehaviour) {
  const mmc::testing::TestDir dir;
  const std::string map = LearnMap(dir / "learn", 2.0, 5.0);
  const motormap::MotorMap a = motormap::MotorMap::Load(map);
  const std::string copy = dir / "copy.bin";
  a.Save(copy);
  const RunResult r1 = Deploy(map, 2.0, {"duration_s=7", "log.window_settle_s=0.5"});
  const RunResult r2 = Deploy(copy, 2.0, {"duration_s=7", "log.window_settle_s=0.5"});
  ASSERT_EQ(r1.status, RunStatus::kCompleted);
  EXPECT_EQ(r1.final_state.p_WB, r2.final_state.p_WB);  // bit-identical runs
  EXPECT_EQ(r1.final_state.q, r2.final_state.q);
  EXPECT_EQ(Window(r1, 1, "mean_pitch_deg"), Window(r2, 1, "mean_pitch_deg"));
}

// The mean roll over 30..40 s with 4.5 kg at (0.05, -0.05, 0.06) m, the map learning from
// 2 s with `sets` (none: MPC-WBIC alone).
double LateralPayloadRoll(std::vector<std::string> sets) {
  if (sets.empty()) sets = {"motor_map.mode=off"};
  for (const char* s : {"duration_s=40", "log.metrics_start_s=30", "load.payload_kg=4.5",
                        "load.payload_pos_m=[0.05, -0.05, 0.06]", "motor_map.save_file=\"\""}) {
    sets.push_back(s);
  }
  const RunResult r = RunScenario(LoadScenario(DataPath("experiments/loads/learn_grid.yaml"), sets), "");
  EXPECT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  return r.steady.attitude.roll().mean();
}

TEST(MotorMapLoopTest, TheAttitudeMapCancelsMostOfALateralPayloadsRoll) {
  const double alone = LateralPayloadRoll({});
  const double attitude_map = LateralPayloadRoll({"motor_map.axes=roll_pitch"});
  // the load grid's attitude_map_roll_torque: 25 Hz, its schedule over 100 s
  const double roll_torque = LateralPayloadRoll(
      {"motor_map.axes=roll_pitch", "motor_map.output=roll_torque", "motor_map.map.explore_ref_reward=1",
       "motor_map.map.phase_bins=13", "motor_map.learn_period_s=0.04", "motor_map.map.iterations_per_epoch=5",
       "motor_map.map.epochs=500"});
  // measured: 6.90 deg alone; after 28 s of learning -0.46 deg with the attitude map, 1.20
  // with the roll torque
  EXPECT_GT(alone, 4.5);
  EXPECT_LT(alone, 9.0);
  EXPECT_LT(std::abs(attitude_map), 0.5 * alone);
  EXPECT_LT(std::abs(attitude_map), 1.4);
  EXPECT_LT(std::abs(roll_torque), 0.5 * alone);
  EXPECT_LT(std::abs(roll_torque), 2.4);
}

TEST(MotorMapLoopTest, BadMapFileIsAClearConfigError) {
  const mmc::testing::TestDir dir;
  const std::string bad = dir / "not_a_map.bin";
  std::ofstream(bad) << "garbage";
  try {
    ClosedLoop sim(Load("test_in_place.yaml", {"motor_map.load_file=" + bad}));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("motor_map.load_file"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not_a_map.bin"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mmc::experiment
