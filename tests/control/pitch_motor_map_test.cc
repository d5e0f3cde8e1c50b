// The pitch motor map as a compensator: its inputs in degrees, its on/off switching, the
// mirror projection and the clamp of what it applies.
#include "control/mmc/pitch_motor_map.h"

#include <gtest/gtest.h>

namespace mmc::control {
namespace {

PitchMotorMapParams Deployed() {
  PitchMotorMapParams p;
  p.mode = "deploy";
  p.map.rows = p.map.cols = 3;
  p.map.epochs = 1;
  return p;
}

// Every neuron of the map outputs `out`.
void FillOutputs(PitchMotorMap* mm, const Eigen::VectorXd& out) {
  auto& map = mm->map();
  for (int i = 0; i < map.size(); ++i) map.SetNeuron(i, map.input_weights().row(i).transpose(), out);
}

Eigen::VectorXd Pattern() {
  Eigen::VectorXd o(12);
  o << 10, 3, 20, /*FL*/ 6, 5, 40, /*HR*/ -2, 0, 8, /*HL*/ 4, -4, 2;
  return o;
}

TEST(PitchMotorMapTest, MirroringAppliesTheMirrorImagesOfTheMeanLeftRightForce) {
  PitchMotorMap mm(Deployed());
  FillOutputs(&mm, Pattern());
  CompensatorOutput out;
  mm.Update(RobotState{}, {}, &out);
  EXPECT_EQ(out.f_B[kFL], Vec3(8.0, 1.0, 30.0));   // x and z averaged, y half the difference
  EXPECT_EQ(out.f_B[kFR], Vec3(8.0, -1.0, 30.0));  // its mirror image in y
  EXPECT_EQ(out.f_B[kHL], Vec3(1.0, -2.0, 5.0));
  EXPECT_EQ(out.f_B[kHR], Vec3(1.0, 2.0, 5.0));
  EXPECT_EQ(out.rpy_ref_offset, Vec3::Zero());
}

TEST(PitchMotorMapTest, WithoutMirroringTheClampLimitsEveryComponent) {
  PitchMotorMapParams p = Deployed();
  p.mirror_symmetric = false;
  p.max_force_n = 15.0;
  PitchMotorMap mm(p);
  FillOutputs(&mm, Pattern());
  CompensatorOutput out;
  mm.Update(RobotState{}, {}, &out);
  EXPECT_EQ(out.f_B[kFR], Vec3(10.0, 3.0, 15.0));
  EXPECT_EQ(out.f_B[kFL], Vec3(6.0, 5.0, 15.0));
  EXPECT_EQ(out.f_B[kHR], Vec3(-2.0, 0.0, 8.0));
}

TEST(PitchMotorMapTest, TheClampLimitsTheMirroredForceNotTheStoredOnes) {
  PitchMotorMapParams p = Deployed();
  p.max_force_n = 60.0;
  PitchMotorMap mm(p);
  Eigen::VectorXd o = Eigen::VectorXd::Zero(12);
  o[2] = -34.0;   // FR f_z: stored left and right weights that wandered apart
  o[5] = 90.0;    // FL f_z
  o[8] = 100.0;   // HR f_z
  o[11] = 40.0;   // HL f_z
  FillOutputs(&mm, o);
  CompensatorOutput out;
  mm.Update(RobotState{}, {}, &out);
  // the mean of the stored pair, within the clamp; clamping first would give 13 and 50
  EXPECT_EQ(out.f_B[kFR].z(), 28.0);
  EXPECT_EQ(out.f_B[kFL].z(), 28.0);
  EXPECT_EQ(out.f_B[kHR].z(), 60.0);  // the mean, 70, clamped
  EXPECT_EQ(out.f_B[kHL].z(), 60.0);
}

TEST(PitchMotorMapTest, TogglesSwitchItOffAndOn) {
  PitchMotorMapParams p = Deployed();
  p.toggle_times_s = {1.0, 2.0};
  PitchMotorMap mm(p);
  FillOutputs(&mm, Pattern());
  CompensatorOutput out;
  RobotState s;
  const double expect_fz[] = {30.0, 0.0, 30.0};
  for (int k = 0; k < 3; ++k) {
    s.time_s = 0.5 + k;
    mm.Update(s, {}, &out);
    EXPECT_EQ(out.f_B[kFL].z(), expect_fz[k]) << s.time_s;
  }
  mm.SetEnabled(false);  // the viewer's key overrides the schedule
  s.time_s = 3.0;
  mm.Update(s, {}, &out);
  EXPECT_EQ(out.f_B[kFL].z(), 0.0);
}

TEST(PitchMotorMapTest, ItsRewardIsInDegrees) {
  PitchMotorMap mm(Deployed());
  RobotState s;
  s.rpy.y() = 1.0 / kDegPerRad;  // 1 deg nose-down, no rate
  CompensatorOutput out;
  mm.Update(s, {}, &out);
  EXPECT_NEAR(mm.last_reward(), -1.0, 1e-12);  // in radians it would be -3e-4
  s.rpy.y() = 0.0;
  s.w_B.y() = 10.0 / kDegPerRad;  // 10 deg/s: beta edot^2 = 0.1
  mm.Update(s, {}, &out);
  EXPECT_NEAR(mm.last_reward(), -0.1, 1e-12);
}

TEST(PitchMotorMapTest, ItsPeriodIsTheModesRate) {
  PitchMotorMapParams p = Deployed();
  EXPECT_EQ(PitchMotorMap(p).period_s(), 0.0001);
  p.mode = "learn";
  EXPECT_EQ(PitchMotorMap(p).period_s(), 0.01);
  p.map.n_out = 8;
  EXPECT_THROW(PitchMotorMap{p}, ConfigError);
}

}  // namespace
}  // namespace mmc::control
