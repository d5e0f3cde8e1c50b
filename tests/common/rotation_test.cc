#include "common/rotation.h"

#include <gtest/gtest.h>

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

TEST(RotationTest, SkewIsTheCrossProduct) {
  const Vec3 a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_LT((Skew(a) * b - a.cross(b)).norm(), 1e-15);
}

}  // namespace
}  // namespace mmc
