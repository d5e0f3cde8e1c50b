// Forces projected onto those that turn the body about chosen axes only.
#include "control/compensation/stance_projection.h"

#include <gtest/gtest.h>

#include <random>

namespace mmc::control {
namespace {

// A level body at the origin with its feet under the hips of a 0.4 x 0.2 m stance, 0.3 m
// below; FR and HL in stance, as in one half of a trot.
RobotState Trot() {
  RobotState s;
  const double x[4] = {0.2, 0.2, -0.2, -0.2}, y[4] = {-0.1, 0.1, -0.1, 0.1};
  for (int leg = 0; leg < kNumLegs; ++leg) s.p_WF[leg] = Vec3(x[leg], y[leg], -0.3);
  return s;
}
constexpr std::array<bool, kNumLegs> kDiagonal = {true, false, false, true};

// A pitch couple: the front foot pushes 10 N more, the hind one 10 N less.
LegVectors PitchCouple() {
  LegVectors f = ZeroLegVectors();
  f[kFR] = Vec3(0.0, 0.0, -10.0);
  f[kHL] = Vec3(0.0, 0.0, 10.0);
  f[kFL] = Vec3(1.0, 2.0, 3.0);  // in swing: untouched
  return f;
}

TEST(StanceProjectionTest, APitchCoupleOnADiagonalPairAlsoRolls) {
  // the reactions +10 N at (0.2, -0.1, -0.3) and -10 N at (-0.2, 0.1, -0.3): by hand,
  // (-1, -2, 0) N m each
  const Vec3 m = StanceMoment(Trot(), Vec3::Zero(), kDiagonal, PitchCouple());
  EXPECT_NEAR((m - Vec3(-2.0, -4.0, 0.0)).norm(), 0.0, 1e-12) << m.transpose();
  // a couple has no net force; the swing foot's (1, 2, 3) N does not act
  EXPECT_EQ(StanceForce(kDiagonal, PitchCouple()), Vec3::Zero());
}

TEST(StanceProjectionTest, KeepingPitchRemovesTheRollAndYawAndLeavesTheSwingLegs) {
  LegVectors f = PitchCouple();
  ProjectStanceMoment(Trot(), Vec3::Zero(), kDiagonal, MomentAxes::kPitch, &f);
  const Vec3 m = StanceMoment(Trot(), Vec3::Zero(), kDiagonal, f);
  EXPECT_NEAR(m.x(), 0.0, 1e-12);
  EXPECT_NEAR(m.z(), 0.0, 1e-12);
  EXPECT_LT(m.y(), -1.0);  // a good part of the pitch moment stays
  EXPECT_EQ(f[kFL], Vec3(1.0, 2.0, 3.0));
  // the roll is cancelled mostly by lateral forces, the same on both feet (no yaw)
  EXPECT_NEAR(f[kFR].y(), f[kHL].y(), 1e-12);
  EXPECT_GT(std::abs(f[kFR].y()), 1.0);
}

TEST(StanceProjectionTest, WithoutLateralForcesTheRollIsCancelledInTheSagittalPlane) {
  LegVectors f = PitchCouple();
  f[kFR].x() = -3.0;  // a fore-aft force on each stance foot: a pitch moment with no roll
  f[kHL].x() = -3.0;
  f[kHL].y() = 4.0;
  ProjectStanceMoment(Trot(), Vec3::Zero(), kDiagonal, MomentAxes::kPitch, &f, /*lateral=*/false);
  const Vec3 m = StanceMoment(Trot(), Vec3::Zero(), kDiagonal, f);
  EXPECT_NEAR(m.x(), 0.0, 1e-12);
  EXPECT_NEAR(m.z(), 0.0, 1e-12);
  EXPECT_LT(m.y(), -1.0);
  EXPECT_EQ(f[kFR].y(), 0.0);
  EXPECT_EQ(f[kHL].y(), 0.0);
  EXPECT_EQ(f[kFL], Vec3(1.0, 2.0, 3.0));
  // the nearest such pattern: its correction is orthogonal to every sagittal pattern with
  // neither roll nor yaw
  LegVectors g = ZeroLegVectors();
  g[kFR] = Vec3(2.0, 7.0, -1.0);
  g[kHL] = Vec3(-5.0, 1.0, 3.0);
  ProjectStanceMoment(Trot(), Vec3::Zero(), kDiagonal, MomentAxes::kPitch, &g, false);
  LegVectors sagittal = PitchCouple();
  sagittal[kFR].x() = sagittal[kHL].x() = -3.0;
  double dot = 0.0;
  for (int leg : {kFR, kHL}) dot += (f[leg] - sagittal[leg]).dot(g[leg]);
  EXPECT_NEAR(dot, 0.0, 1e-9);
}

TEST(StanceProjectionTest, TheProjectionIsTheNearestForcePatternWithNoRollOrYaw) {
  // its correction is orthogonal to every stance force pattern that makes neither roll nor
  // yaw: no other pattern with that property is closer to the original
  const RobotState s = Trot();
  LegVectors f = PitchCouple();
  ProjectStanceMoment(s, Vec3::Zero(), kDiagonal, MomentAxes::kPitch, &f);
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 5.0);
  for (int trial = 0; trial < 20; ++trial) {
    LegVectors g = ZeroLegVectors();
    for (int leg : {kFR, kHL}) g[leg] = Vec3(n(rng), n(rng), n(rng));
    ProjectStanceMoment(s, Vec3::Zero(), kDiagonal, MomentAxes::kPitch, &g);  // now free of roll and yaw
    double dot = 0.0;
    for (int leg : {kFR, kHL}) dot += (f[leg] - PitchCouple()[leg]).dot(g[leg]);
    EXPECT_NEAR(dot, 0.0, 1e-9) << trial;
  }
}

TEST(StanceProjectionTest, ATiltedBodyUsesItsOwnFrameAndTheComOffset) {
  RobotState s = Trot();
  s.R_WB = Eigen::AngleAxisd(0.2, Vec3::UnitY()).toRotationMatrix();
  for (auto& p : s.p_WF) p = s.R_WB * p;  // the same feet, seen from the tilted body
  LegVectors f = PitchCouple();
  const Vec3 com_B(0.03, 0.0, 0.0);
  ProjectStanceMoment(s, com_B, kDiagonal, MomentAxes::kRoll, &f);
  // the lever arms in B from the COM, written out: the body's tilt does not move them
  const Vec3 r_FR(0.2 - 0.03, -0.1, -0.3), r_HL(-0.2 - 0.03, 0.1, -0.3);
  const Vec3 m = -(r_FR.cross(f[kFR]) + r_HL.cross(f[kHL]));
  EXPECT_NEAR(m.y(), 0.0, 1e-12);
  EXPECT_NEAR(m.z(), 0.0, 1e-12);
  EXPECT_GT(std::abs(m.x()), 0.5);
}

TEST(StanceProjectionTest, WithNoFootInStanceNothingChanges) {
  LegVectors f = PitchCouple();
  ProjectStanceMoment(Trot(), Vec3::Zero(), {false, false, false, false}, MomentAxes::kPitch, &f);
  EXPECT_EQ(f[kFR], PitchCouple()[kFR]);
}

TEST(StanceProjectionTest, TheLeastNetForceOfASagittalPitchMomentIsItsForeAftPush) {
  // a pitch moment with neither roll nor yaw, made by vertical and fore-aft forces on the
  // diagonal pair, plus 20 N up on each foot
  LegVectors f = PitchCouple();
  f[kFR] += Vec3(-3.0, 0.0, 20.0);
  f[kHL] += Vec3(-3.0, 0.0, 20.0);
  ProjectStanceMoment(Trot(), Vec3::Zero(), kDiagonal, MomentAxes::kPitch, &f, /*lateral=*/false);
  const Vec3 m = StanceMoment(Trot(), Vec3::Zero(), kDiagonal, f);
  ASSERT_GT(StanceForce(kDiagonal, f).z(), 30.0);
  LeastNetForce(Trot(), Vec3::Zero(), kDiagonal, &f, /*lateral=*/false);
  EXPECT_NEAR((StanceMoment(Trot(), Vec3::Zero(), kDiagonal, f) - m).norm(), 0.0, 1e-9);
  // with no roll a vertical couple cannot stay (it rolls as it pitches) and an equal pair
  // does not pitch about a COM midway: what is left is the fore-aft push, M_y = 0.3 F_x
  for (int leg : {kFR, kHL}) {
    EXPECT_NEAR(f[leg].z(), 0.0, 1e-9);
    EXPECT_EQ(f[leg].y(), 0.0);
  }
  EXPECT_NEAR((StanceForce(kDiagonal, f) - Vec3(m.y() / 0.3, 0.0, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_EQ(f[kFL], Vec3(1.0, 2.0, 3.0));
}

TEST(StanceProjectionTest, TheLeastNetForceKeepsTheMomentOfAnyStance) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 10.0);
  const RobotState s = Trot();
  const Vec3 com_B(0.02, -0.01, 0.01);
  const std::array<std::array<bool, kNumLegs>, 3> stances = {
      {{true, true, true, true}, {true, false, false, true}, {false, true, false, false}}};
  for (const auto& stance : stances) {
    for (int trial = 0; trial < 10; ++trial) {
      LegVectors f = ZeroLegVectors();
      for (auto& leg : f) leg = Vec3(n(rng), n(rng), n(rng));
      const LegVectors before = f;
      const Vec3 m = StanceMoment(s, com_B, stance, f);
      LeastNetForce(s, com_B, stance, &f);
      EXPECT_NEAR((StanceMoment(s, com_B, stance, f) - m).norm(), 0.0, 1e-8);
      // four feet hold any moment with no net force at all; two, with less than before
      const double net = StanceForce(stance, f).norm(), was = StanceForce(stance, before).norm();
      if (stance[kFL] && stance[kFR]) {
        EXPECT_LT(net, 1e-8);
      } else {
        EXPECT_LE(net, was + 1e-9);
      }
      for (int leg = 0; leg < kNumLegs; ++leg) {
        if (!stance[leg]) {
          EXPECT_EQ(f[leg], before[leg]);
        }
      }
    }
  }
}

}  // namespace
}  // namespace mmc::control
