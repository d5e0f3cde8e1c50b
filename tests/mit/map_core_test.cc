// The robot side alone, as mmc_ctrl builds it: the map core's target (cmake/MapCore.cmake)
// with nothing of MuJoCo. The map learns behind the hook at MIT's 2 ms tick and saves its
// file; a deployed map started from that file then acts on the stance legs (the only ones
// MMC_Controller applies) within the safety stage's limit. A source missing from the
// core's list fails this test's link.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "common/rotation.h"
#include "compensators/motor_map/attitude_motor_map.h"
#include "mit/stack_hook.h"
#include "support/test_dir.h"

namespace mmc::mit {
namespace {

constexpr double kTickS = 0.002;
constexpr double kMaxForceN = 40.0;

// MIT's trot from the hook's side: diagonal pairs swapping every half cycle, the body
// nose-down by pitch_deg; feet below the hips (m, B).
mmc_cs::HookInput Input(int tick, double pitch_deg) {
  mmc_cs::HookInput in;
  in.time_s = tick * kTickS;
  in.dt_s = kTickS;
  in.gait_period_s = 0.26;
  in.cycle_phase = std::fmod(in.time_s / in.gait_period_s, 1.0);
  const Mat3 R = RotationFromRpy(Vec3(0.0, pitch_deg * M_PI / 180.0, 0.0));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) in.R_WB[i][j] = R(i, j);
  }
  in.p_W[2] = 0.29;
  const bool first_pair = in.cycle_phase < 0.5;
  for (int k = 0; k < 4; ++k) {
    in.p_BF[k][0] = k < 2 ? 0.19 : -0.19;
    in.p_BF[k][1] = k % 2 ? 0.1 : -0.1;
    in.p_BF[k][2] = -0.29;
    in.stance[k] = (k == 0 || k == 3) == first_pair;  // FR+HL, then FL+HR
  }
  return in;
}

struct Robot {
  explicit Robot(compensators::AttitudeMotorMapParams p) {
    auto m = std::make_unique<compensators::AttitudeMotorMap>(p);
    map = m.get();
    std::vector<std::unique_ptr<control::Compensator>> list;
    list.push_back(std::move(m));
    stack = std::make_unique<control::CompensatorStack>(std::move(list),
                                                        control::CompensationLimits{kMaxForceN, 1e5}, kTickS);
    hook = std::make_unique<StackHook>(stack.get(), nullptr, LegPermutation{0, 1, 2, 3});
  }
  const compensators::AttitudeMotorMap* map;
  std::unique_ptr<control::CompensatorStack> stack;
  std::unique_ptr<StackHook> hook;
};

compensators::AttitudeMotorMapParams MapParams(compensators::MapMode mode) {
  compensators::AttitudeMotorMapParams p;
  p.mode = mode;
  p.deploy_period_s = kTickS;
  p.map.seed = 7;
  return p;
}

TEST(MapCoreTest, ALearnedMapSavedByTheRobotSideActsWithinTheLimit) {
  testing::TestDir dir;
  const std::string file = dir / "mmc-map.bin";
  Robot learner(MapParams(compensators::MapMode::kLearn));
  learner.hook->Reset(Input(0, -4.0));
  double f[4][3];
  // 10 s, 1000 updates; the lean swings, so that the rewards change and the outputs learn
  for (int t = 1; t <= 5000; ++t) learner.hook->Compute(Input(t, -4.0 + 2.0 * std::sin(t * kTickS * 5.0)), f);
  learner.map->Save(file);

  auto deployed_params = MapParams(compensators::MapMode::kDeploy);
  deployed_params.load_file = file;
  Robot deployed(deployed_params);
  deployed.hook->Reset(Input(0, -4.0));
  double peak_n = 0.0, stance_sum_n = 0.0;
  for (int t = 1; t <= 1000; ++t) {
    const mmc_cs::HookInput in = Input(t, -4.0);
    deployed.hook->Compute(in, f);
    for (int k = 0; k < 4; ++k) {
      const double n = std::sqrt(f[k][0] * f[k][0] + f[k][1] * f[k][1] + f[k][2] * f[k][2]);
      peak_n = std::max(peak_n, n);
      if (in.stance[k]) stance_sum_n += n;
    }
  }
  EXPECT_TRUE(deployed.map->deployed());
  EXPECT_LE(peak_n, kMaxForceN + 1e-9);
  // measured 14.6 N a stance leg: the file held a learned map (an empty one gives 0)
  EXPECT_GT(stance_sum_n / 2000.0, 5.0);
}

TEST(MapCoreTest, AMissingMapFileIsAClearError) {
  testing::TestDir dir;
  auto p = MapParams(compensators::MapMode::kDeploy);
  p.load_file = dir / "absent.bin";
  try {
    Robot robot(p);
    FAIL() << "a missing map file was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("absent.bin"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mmc::mit
