#include "sim/actuator.h"

#include <gtest/gtest.h>

#include "support/robot.h"

namespace mmc::sim {
namespace {

// The Mini Cheetah's motors: its robot YAML's model, its MJCF's caps.
ActuatorModel MiniCheetahMotors(bool enabled = true) {
  const model::RobotDescription& r = support::MiniCheetah().robot;
  ActuatorParams p;
  p.enabled = enabled;
  return ActuatorModel(p, r.params.motor, r.torque_limit_nm);
}

TEST(ActuatorTest, CapsAtRestComeFromTheMjcf) {
  const ActuatorModel a = MiniCheetahMotors();
  EXPECT_DOUBLE_EQ(a.Torque(0, 100.0, 0.0), 17.0);
  EXPECT_DOUBLE_EQ(a.Torque(4, -100.0, 0.0), -17.0);
  EXPECT_DOUBLE_EQ(a.Torque(11, 100.0, 0.0), 26.0);
  EXPECT_DOUBLE_EQ(a.Torque(2, 5.0, 0.0), 5.0);  // within the envelope it is exact
}

TEST(ActuatorTest, TorqueSpeedEnvelope) {
  const ActuatorModel a = MiniCheetahMotors();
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

TEST(ActuatorTest, DisabledOrIdealModelOnlyCaps) {
  EXPECT_DOUBLE_EQ(MiniCheetahMotors(false).Torque(1, 100.0, 39.0), 17.0);
  model::MotorParams ideal;
  Vec12 caps = Vec12::Constant(50.0);
  caps[5] = 80.0;
  const ActuatorModel a(ActuatorParams{}, ideal, caps);
  EXPECT_DOUBLE_EQ(a.Torque(1, 100.0, 39.0), 50.0);
  EXPECT_DOUBLE_EQ(a.Torque(5, -100.0, 39.0), -80.0);
}

TEST(ActuatorTest, RejectsBadParams) {
  model::MotorParams p;
  p.resistance_ohm = -1;
  EXPECT_THROW(ActuatorModel(ActuatorParams{}, p, Vec12::Ones()), ConfigError);
}

}  // namespace
}  // namespace mmc::sim
