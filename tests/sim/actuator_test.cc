#include "sim/actuator.h"

#include <gtest/gtest.h>

namespace mmc::sim {
namespace {

TEST(ActuatorTest, CapsAtRest) {
  const ActuatorModel a{ActuatorParams{}};
  EXPECT_DOUBLE_EQ(a.Torque(0, 100.0, 0.0), 17.0);
  EXPECT_DOUBLE_EQ(a.Torque(1, -100.0, 0.0), -17.0);
  EXPECT_DOUBLE_EQ(a.Torque(2, 100.0, 0.0), 26.0);
  EXPECT_DOUBLE_EQ(a.Torque(2, 5.0, 0.0), 5.0);  // within the envelope it is exact
}

TEST(ActuatorTest, TorqueSpeedEnvelope) {
  const ActuatorModel a{ActuatorParams{}};
  // the torque available vanishes at V / (2 KT G): 40 rad/s (ab/ad, hip), 25.7 (knee)
  EXPECT_NEAR(a.Torque(1, 100.0, 40.0), 0.0, 1e-9);
  EXPECT_NEAR(a.Torque(2, 100.0, 24.0 / (0.1 * 9.33)), 0.0, 1e-9);
  // at 30 rad/s the hip has G 1.5 KT (V - 2 KT G qd) / R = 6 * 0.075 * 6 / 0.173 N m
  EXPECT_NEAR(a.Torque(1, 100.0, 30.0), 6 * 0.075 * (24.0 - 18.0) / 0.173, 1e-9);
  // monotone in speed, and braking (torque against the motion) keeps the full cap
  double prev = 1e9;
  for (double qd = 0; qd <= 40; qd += 2) {
    const double t = a.Torque(0, 100.0, qd);
    EXPECT_LE(t, prev + 1e-12);
    prev = t;
  }
  EXPECT_DOUBLE_EQ(a.Torque(1, -100.0, 30.0), -17.0);
}

TEST(ActuatorTest, DisabledModelOnlyCaps) {
  ActuatorParams p;
  p.enabled = false;
  const ActuatorModel a{p};
  EXPECT_DOUBLE_EQ(a.Torque(1, 100.0, 39.0), 17.0);
}

TEST(ActuatorTest, RejectsBadParams) {
  ActuatorParams p;
  p.resistance_ohm = -1;
  EXPECT_THROW(ActuatorModel{p}, ConfigError);
}

}  // namespace
}  // namespace mmc::sim
