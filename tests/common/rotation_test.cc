#include "common/rotation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace mmc {
namespace {

TEST(RotationTest, RpyRoundTripAndPitchIsNoseDown) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int i = 0; i < 100; ++i) {
    const Vec3 rpy(u(rng), u(rng), 2 * u(rng));
    EXPECT_LT((RpyFromRotation(RotationFromRpy(rpy)) - rpy).norm(), 1e-12);
  }
  // a positive pitch turns the nose (body +x) toward world -z
  const Vec3 nose = RotationFromRpy(Vec3(0, 0.2, 0)) * Vec3::UnitX();
  EXPECT_LT(nose.z(), 0.0);
}

// Every orientation: rotations drawn uniformly over SO(3) (normalised Gaussian
// quaternions) come back from their (roll, pitch, yaw), which fall in [-pi, pi],
// [-pi/2, pi/2] and [-pi, pi].
TEST(RotationTest, EveryRotationRoundTripsThroughItsAngles) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  double max_pitch = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Quat q = Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
    const Mat3 R = q.toRotationMatrix();
    const Vec3 rpy = RpyFromRotation(R);
    ASSERT_TRUE(rpy.allFinite());
    EXPECT_LE(std::abs(rpy.x()), M_PI);
    EXPECT_LE(std::abs(rpy.y()), M_PI / 2);
    EXPECT_LE(std::abs(rpy.z()), M_PI);
    // near pitch = +-pi/2 roll and yaw are ill-conditioned: the error grows as 1/cos(pitch)
    EXPECT_LT((RotationFromRpy(rpy) - R).norm(), 1e-13 / std::max(std::cos(rpy.y()), 1e-3)) << i;
    max_pitch = std::max(max_pitch, std::abs(rpy.y()));
  }
  EXPECT_GT(max_pitch, 1.55);  // the samples reach close to the singularity
  // the angles themselves, over the whole range away from the singularity
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), pitch(-1.56, 1.56);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 rpy(angle(rng), pitch(rng), angle(rng));
    EXPECT_LT((RpyFromRotation(RotationFromRpy(rpy)) - rpy).norm(), 1e-9) << rpy.transpose();
  }
}

// At the singularity (nose straight down or up) the angles stay finite, and rounding that
// puts |R(2, 0)| a hair over 1 does not make them NaN.
TEST(RotationTest, ThePitchSingularityGivesFiniteAnglesThatRebuildTheRotation) {
  for (double sign : {1.0, -1.0}) {
    for (double roll : {0.0, 0.7, -2.5}) {
      const Mat3 R = RotationFromRpy(Vec3(roll, sign * M_PI / 2, 0.3));
      const Vec3 rpy = RpyFromRotation(R);
      ASSERT_TRUE(rpy.allFinite());
      EXPECT_LE(std::abs(rpy.x()), M_PI);
      EXPECT_NEAR(rpy.y(), sign * M_PI / 2, 1e-7);
      EXPECT_LT((RotationFromRpy(rpy) - R).norm(), 1e-7);
    }
    Mat3 over = Mat3::Zero();  // R(2, 0) = -sign (1 + 1e-15): a rotation up to rounding
    over(2, 0) = -sign * (1.0 + 1e-15);
    over(0, 2) = sign;
    over(1, 1) = 1.0;
    EXPECT_TRUE(RpyFromRotation(over).allFinite());
  }
}

TEST(RotationTest, AQuaternionIsNormalisedBeforeItBecomesARotation) {
  const double wxyz[4] = {2.0, 0.0, 0.0, 2.0};  // 90 deg about z, length 2.83
  const Mat3 R = RotationFromWxyz(wxyz);
  EXPECT_LT((R * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-15);
  EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-15);
}

TEST(RotationTest, SkewIsTheCrossProduct) {
  const Vec3 a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_LT((Skew(a) * b - a.cross(b)).norm(), 1e-15);
}

}  // namespace
}  // namespace mmc
