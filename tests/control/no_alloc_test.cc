// The WBIC tick allocates nothing once it has run with the trot's contact count.
#include <gtest/gtest.h>

#include "control/wbc/wbic.h"
#include "support/alloc_counter.h"
#include "support/robot.h"

namespace mmc::control {
namespace {

TEST(ControlNoAllocTest, WbicTicksDoNotAllocate) {
  const support::LoadedRobot& mc = support::MiniCheetah();
  RobotState s = support::StateAt(mc.robot, mc.robot.StandPose().head<3>(), Vec3(0.0, 0.0, 0.29));
  Wbic wbic(mc.model.get(), mc.robot, WbicParams{}, 0.4);
  WbicCommand cmd;
  cmd.p_des_W = Vec3(0.0, 0.0, 0.29);
  WbicOutput out;
  // the two diagonal pairs of a trot in turn, each pushing its swing feet forward
  auto tick = [&](int k) {
    const bool pair = k % 2 == 0;
    cmd.stance = {pair, !pair, !pair, pair};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      cmd.f_mpc_W[leg] = cmd.stance[leg] ? Vec3(0.0, 0.0, 44.0) : Vec3::Zero();
      cmd.swing[leg].p = s.p_WF[leg] + Vec3(0.02, 0.0, 0.04);
    }
    s.rpy.y() = 0.01 * (k % 5);
    wbic.Update(s, cmd, &out);
  };
  tick(0);
  const long before = mmc::testing::AllocationCount();
  int ok = 0;
  for (int k = 1; k <= 50; ++k) {
    tick(k);
    ok += out.qp_ok;
  }
  EXPECT_EQ(mmc::testing::AllocationCount() - before, 0);
  EXPECT_EQ(ok, 50);
}

}  // namespace
}  // namespace mmc::control
