// Closed-loop acceptance of the MPC-WBIC trot on the full MuJoCo model.
#include <gtest/gtest.h>

#include <cmath>

#include "common/resources.h"
#include "experiment/closed_loop.h"
#include "experiment/runner.h"

namespace mmc::experiment {
namespace {

Scenario Load(const std::string& file, const std::vector<std::string>& overrides = {}) {
  return LoadScenario(DataPath("experiments/" + file), overrides);
}

TEST(LocomotionTest, NominalTrotInPlaceFor30s) {
  const Scenario s = Load("trot_in_place.yaml");
  ASSERT_EQ(s.duration_s, 30.0);
  const RunResult r = RunScenario(s, "");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  // measured: |pitch| 0.33 deg, height 0.288 m, drift 0.3 mm over the last 25 s
  EXPECT_LT(r.steady.abs_pitch_deg.mean(), 0.5);
  EXPECT_NEAR(r.steady.height_m.mean(), 0.29, 0.005);
  EXPECT_LT((r.steady.p_end - r.steady.p_start).head<2>().norm(), 0.001);
  EXPECT_EQ(r.mpc_failures, 0);
  EXPECT_EQ(r.wbic_failures, 0);
}

TEST(LocomotionTest, NominalWalkAtOneMetrePerSecond) {
  const Scenario s = Load("walk_1mps.yaml");
  ASSERT_EQ(s.log.metrics_start_s, 4.0);  // the last 8 s of 12
  const RunResult r = RunScenario(s, "");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  // measured: 1.0003 m/s, 0.8 mm sideways over 8 m, 0.19 deg nose-down (2.5 deg with
  // the stance damping dragging the feet and lever arms held over the MPC's horizon)
  EXPECT_NEAR(r.steady.vx_mps.mean(), 1.0, 0.01);
  EXPECT_LT(std::abs(r.steady.attitude.pitch().mean()), 0.5);
  EXPECT_LT(std::abs(r.final_state.p_WB.y() - r.initial_state.p_WB.y()), 0.003);
}

TEST(LocomotionTest, FrontLoadLeansTheNoseDownWithoutAFall) {
  for (const char* file : {"trot_in_place.yaml", "walk_1mps.yaml"}) {
    const Scenario nominal = Load(file, {"duration_s=10"});
    const Scenario loaded = Load(file, {"duration_s=10", "load.front_leg_mass_scale=2"});
    const RunResult rn = RunScenario(nominal, ""), rl = RunScenario(loaded, "");
    ASSERT_EQ(rl.status, RunStatus::kCompleted) << file << ": " << rl.fall_reason;
    // several degrees nose-down (measured 3.0 in place, 2.7 walking), far beyond the
    // nominal robot's lean
    EXPECT_GT(rl.steady.attitude.pitch().mean(), 2.0) << file;
    EXPECT_LT(rl.steady.attitude.pitch().mean(), 7.0) << file;
    EXPECT_GT(rl.steady.attitude.pitch().mean() - rn.steady.attitude.pitch().mean(), 2.0) << file;
  }
}

// The baselines in the loop, front legs x2 in place (the MPC-WBIC alone: 3.03 deg): the
// L1 controller brings the lean to about the oracle's (measured 0.53 deg from 5 to 10 s),
// the attitude PI with it removes the rest (0.00 deg).
TEST(LocomotionTest, L1AdaptiveAndTheAttitudePiCancelTheFrontLoad) {
  const std::vector<std::string> loaded = {"duration_s=10", "log.metrics_start_s=5",
                                           "load.front_leg_mass_scale=2", "l1_adaptive.enabled=true"};
  const RunResult l1 = RunScenario(Load("trot_in_place.yaml", loaded), "");
  ASSERT_EQ(l1.status, RunStatus::kCompleted) << l1.fall_reason;
  EXPECT_GT(l1.steady.attitude.pitch().mean(), 0.25);
  EXPECT_LT(l1.steady.attitude.pitch().mean(), 1.0);
  std::vector<std::string> with_pi = loaded;
  with_pi.push_back("attitude_pi.enabled=true");
  const RunResult both = RunScenario(Load("trot_in_place.yaml", with_pi), "");
  ASSERT_EQ(both.status, RunStatus::kCompleted) << both.fall_reason;
  EXPECT_LT(std::abs(both.steady.attitude.pitch().mean()), 0.1);
}

TEST(LocomotionTest, CrossesAlternatingFourteenDegreeSlopes) {
  for (const char* v : {"0.5", "1.0"}) {
    const Scenario s = Load("slopes.yaml", {std::string("locomotion.command.vx_mps=") + v});
    ASSERT_EQ(s.terrain.slope_deg, 14.0);
    const RunResult r = RunScenario(s, "");
    ASSERT_EQ(r.status, RunStatus::kCompleted) << v << ": " << r.fall_reason;
    // slope changes crossed: the boundaries between segments, and onto the first
    int crossed = 0;
    for (int k = 0; k < s.terrain.slope_count; ++k) {
      crossed += r.final_state.p_WB.x() > s.terrain.run_in_m + k * s.terrain.slope_length_m;
    }
    EXPECT_GE(crossed, 4) << "at " << v << " m/s, x = " << r.final_state.p_WB.x();
  }
}

TEST(LocomotionTest, MpcOnlyModeTrotsInPlaceFor30s) {
  const RunResult r = RunScenario(Load("trot_in_place.yaml", {"locomotion.mode=mpc_only"}), "");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_reason;
  EXPECT_EQ(r.mpc_failures, 0);
  // Without the WBIC the joint PD tracks only the swing feet: the trot stands level within
  // a degree (measured over 5-10 s: pitch 0.62 deg, roll ripple 0.075 deg, 0.6 mm of drift).
  EXPECT_NEAR(r.steady.height_m.mean(), 0.289, 0.01);
  EXPECT_LT(std::abs(r.steady.attitude.pitch().mean()), 1.5);
  EXPECT_LT(r.steady.attitude.roll_strides().ripple(), 0.2);
  EXPECT_LT((r.steady.p_end - r.steady.p_start).head<2>().norm(), 0.005);
}

TEST(LocomotionTest, PaceAndBoundInPlaceWithoutAFall) {
  auto run = [](const char* gait) {
    return RunScenario(Load("trot_in_place.yaml", {"duration_s=10", std::string("locomotion.gait=") + gait}), "");
  };
  // A pace's stance pairs are one side's legs: it rocks in roll (measured: sd 2.7 deg,
  // peak 5.1 deg), not in pitch.
  const RunResult pace = run("pace");
  ASSERT_EQ(pace.status, RunStatus::kCompleted) << pace.fall_reason;
  EXPECT_GT(pace.steady.attitude.roll_strides().ripple(), 0.5);
  EXPECT_LT(pace.steady.attitude.roll().peak_abs(), 10.0);
  EXPECT_LT(std::abs(pace.steady.attitude.pitch().mean()), 0.3);
  // A bound's pairs are left-right mirrored: no roll at all, and a pitch ripple (measured
  // 1.93 deg).
  const RunResult bound = run("bound");
  ASSERT_EQ(bound.status, RunStatus::kCompleted) << bound.fall_reason;
  EXPECT_LT(bound.steady.attitude.roll().peak_abs(), 1e-6);
  EXPECT_GT(bound.steady.attitude.pitch_strides().ripple(), 0.8);
  EXPECT_LT(bound.steady.attitude.pitch_strides().ripple(), 4.0);
  for (const RunResult* r : {&pace, &bound}) {
    EXPECT_LT((r->steady.p_end - r->steady.p_start).head<2>().norm(), 0.05);
  }
}

TEST(LocomotionTest, KalmanEstimatorTracksTheTruthWhileWalking) {
  ClosedLoop sim(Load("walk_1mps.yaml", {"estimator.type=kalman", "duration_s=6",
                                         "plant.gyro_noise_rad_s=0.01", "plant.accel_noise_mps2=0.1"}));
  double sq_p = 0, sq_v = 0;
  int n = 0;
  while (sim.truth().time_s < 6.0) {
    sim.Step();
    if (sim.truth().time_s < 1.0) continue;
    sq_p += (sim.estimate().p_WB - sim.truth().p_WB).squaredNorm();
    sq_v += (sim.estimate().v_WB - sim.truth().v_WB).squaredNorm();
    ++n;
  }
  // RMS over 5 s of trot; without its measurement update the filter drifts by metres.
  // Leg odometry cannot see position: measured 0.09 m, mostly a forward drift of 2 cm/s.
  EXPECT_LT(std::sqrt(sq_p / n), 0.15);  // m
  EXPECT_LT(std::sqrt(sq_v / n), 0.3);   // m/s: touchdown transients dominate
  EXPECT_NEAR(sim.truth().v_WB.x(), 1.0, 0.2);  // and the robot still walks on it
}

}  // namespace
}  // namespace mmc::experiment
