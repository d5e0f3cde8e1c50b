// MMC_Controller inside Cheetah-Software's RobotRunner, through the simulation bridge and
// with no plant (the robot held still in the air): its hook acts only in MIT's locomotion
// state, only on the legs MIT's gait has in stance, and the gamepad's switch takes the
// forces off within the tick.
#include "sim_bridge.h"

#include <gtest/gtest.h>

#include <string>

namespace mmc_cs {
namespace {

class ConstantHook final : public LegForceHook {
 public:
  void Reset(const HookInput&) override { ++resets; }
  void Compute(const HookInput& in, double f_B[4][3]) override {
    for (int k = 0; k < 4; ++k) {
      for (int i = 0; i < 3; ++i) f_B[k][i] = 10.0 * k + i + 1;
    }
    last = in;
  }
  int resets = 0;
  HookInput last;
};

std::string Config(const char* file) { return std::string(MMC_CHEETAH_CONFIG_DIR) + "/" + file; }

TEST(BridgeTest, TheHookActsInLocomotionOnStanceLegsAndTheSwitchStopsItAtOnce) {
  ConstantHook hook;
  BridgeConfig c;
  c.robot_parameters = Config("mini-cheetah-defaults.yaml");
  c.user_parameters = Config("mc-mit-ctrl-user-parameters.yaml");
  c.mmc_parameters = Config("mmc-ctrl-parameters.yaml");
  std::unique_ptr<Bridge> bridge = MakeBridge(c, &hook);
  ASSERT_DOUBLE_EQ(bridge->dt_s(), 0.002);
  BridgeInput in;
  in.accel_B[2] = 9.81f;
  for (int i = 0; i < 4; ++i) in.q[3 * i + 1] = -0.8f, in.q[3 * i + 2] = 1.6f;
  BridgeCommand out;
  // MIT's start-up (3 s) while passive: the hook is never asked
  for (int t = 0; t < 1600; ++t) bridge->Step(in, &out);
  EXPECT_FALSE(bridge->estimate().map_active);
  EXPECT_EQ(hook.resets, 0);
  // recovery stand, then locomotion, as MIT's FSM allows
  in.control_mode = 6;
  for (int t = 0; t < 100; ++t) bridge->Step(in, &out);
  EXPECT_FALSE(bridge->estimate().map_active);
  // a few ticks of its trot (without a plant it soon stops making sense)
  in.control_mode = 4;
  for (int t = 0; t < 30; ++t) bridge->Step(in, &out);
  ASSERT_TRUE(bridge->estimate().locomotion);
  EXPECT_TRUE(bridge->estimate().map_active);
  EXPECT_EQ(hook.resets, 1);
  // the forces reach the stance legs, as the hook gave them, and no swing leg
  const BridgeEstimate& e = bridge->estimate();
  int stance = 0;
  for (int k = 0; k < 4; ++k) {
    stance += e.contact[k] > 0;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(e.f_B[k][i], e.contact[k] > 0 ? 10.0 * k + i + 1 : 0.0);
  }
  EXPECT_EQ(stance, 2);  // a trot
  // B: off at once, in the very tick
  in.map_off = true;
  bridge->Step(in, &out);
  EXPECT_FALSE(bridge->estimate().map_active);
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < 3; ++i) EXPECT_EQ(bridge->estimate().f_B[k][i], 0.0);
  }
  // A: back on, from a reset of the hook
  in.map_off = false;
  bridge->Step(in, &out);
  EXPECT_TRUE(bridge->estimate().map_active);
  EXPECT_EQ(hook.resets, 2);
}

TEST(BridgeTest, AParameterFileWithAFieldMissingIsNamed) {
  ConstantHook hook;
  BridgeConfig c;
  c.robot_parameters = Config("mini-cheetah-defaults.yaml");
  c.user_parameters = Config("mc-mit-ctrl-user-parameters.yaml");
  c.mmc_parameters = Config("mini-cheetah-defaults.yaml");  // another collection
  try {
    MakeBridge(c, &hook);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mini-cheetah-defaults.yaml: not a valid parameter file"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace mmc_cs
