// The attitude PI: its integral acts at zero speed, and its anti-windup lets it leave
// saturation as soon as the error changes sign.
#include "compensators/attitude_pi/attitude_pi.h"

#include <gtest/gtest.h>

namespace mmc::compensators {
using control::CompensatorContext;
using control::CompensatorOutput;
namespace {

AttitudePiParams Params() {
  AttitudePiParams p;
  p.enabled = true;
  p.period_s = 0.01;
  p.kp = 0.0;
  p.ki_per_s = 2.0;
  p.limit_deg = 5.0;
  return p;
}

// The reference offset (roll, pitch) in degrees after `steps` updates at attitude `rpy_deg`.
Vec3 Hold(AttitudePi* pi, const Vec3& rpy_deg, int steps) {
  RobotState s;  // standing still: no speed gate
  s.rpy = rpy_deg / kDegPerRad;
  CompensatorOutput out;
  for (int i = 0; i < steps; ++i) pi->Update(s, {}, &out);
  return out.rpy_ref_offset * kDegPerRad;
}

TEST(AttitudePiTest, ItIntegratesAConstantLeanInPlace) {
  AttitudePi pi(Params());
  // 1 deg nose-down, -0.5 deg roll, for 0.5 s: -ki t e
  const Vec3 u = Hold(&pi, Vec3(-0.5, 1.0, 0.0), 50);
  EXPECT_NEAR(u.y(), -1.0, 1e-9);
  EXPECT_NEAR(u.x(), 0.5, 1e-9);
  EXPECT_EQ(u.z(), 0.0);
}

TEST(AttitudePiTest, TheAntiWindupLeavesSaturationAtOnce) {
  AttitudePi pi(Params());
  // 10 s of a 2 deg lean: saturated at the limit after 1.25 s
  EXPECT_NEAR(Hold(&pi, Vec3(0.0, 2.0, 0.0), 1000).y(), -5.0, 1e-9);
  // without the anti-windup the integral would hold 20 deg s and need 10 s to unwind
  const Vec3 after = Hold(&pi, Vec3(0.0, -2.0, 0.0), 10);
  EXPECT_GT(after.y(), -4.7);
  EXPECT_LT(after.y(), -4.5);
}

TEST(AttitudePiTest, TheProportionalTermAddsToTheIntegral) {
  AttitudePiParams p = Params();
  p.kp = 0.5;
  AttitudePi pi(p);
  EXPECT_NEAR(Hold(&pi, Vec3(0.0, 1.0, 0.0), 1).y(), -0.5 - 2.0 * 0.01, 1e-9);
}

}  // namespace
}  // namespace mmc::compensators
