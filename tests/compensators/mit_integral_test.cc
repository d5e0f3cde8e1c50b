#include "compensators/mit_integral/mit_integral.h"

#include <gtest/gtest.h>

namespace mmc::compensators {
using control::CompensatorContext;
using control::CompensatorOutput;
namespace {

TEST(MitIntegralTest, OnlyActsWhenMovingAndIsClamped) {
  MitIntegral integral{MitIntegralParams{}};
  RobotState s;
  s.rpy.y() = 0.05;  // nose-down
  CompensatorOutput out;
  for (int i = 0; i < 5; ++i) integral.Update(s, {}, &out);
  EXPECT_EQ(out.rpy_ref_offset, Vec3::Zero());  // in place: off
  s.v_WB.x() = 1.0;
  for (int i = 0; i < 5; ++i) integral.Update(s, {}, &out);
  // five periods of 26 ms against 0.05 rad at 1 m/s: a nose-up offset of 6.5 mrad
  EXPECT_NEAR(out.rpy_ref_offset.y(), -0.0065, 1e-9);
  EXPECT_EQ(out.rpy_ref_offset.x(), 0.0);
  // clamped at 0.25 rad s/m: after long enough, 0.25 rad at 1 m/s
  for (int i = 0; i < 500; ++i) integral.Update(s, {}, &out);
  EXPECT_NEAR(out.rpy_ref_offset.y(), -0.25, 1e-12);
}

}  // namespace
}  // namespace mmc::compensators
