#include "control/estimator/ground_plane.h"

#include <gtest/gtest.h>

namespace mmc::control {
namespace {

// z = 0.1 + 0.25 x - 0.05 y: a 14 deg slope along x, a slight one along y
double Plane(double x, double y) { return 0.1 + 0.25 * x - 0.05 * y; }

TEST(GroundPlaneTest, FitsAKnownSlopeFromFourFeet) {
  GroundPlane g;
  g.set_foot_radius(0.015);
  g.Reset(RobotState{});
  LegVectors feet;
  const double xy[4][2] = {{0.2, -0.12}, {0.2, 0.12}, {-0.2, -0.12}, {-0.2, 0.12}};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // foot sites sit one radius above the ground
    feet[leg] = Vec3(xy[leg][0], xy[leg][1], Plane(xy[leg][0], xy[leg][1]) + 0.015);
  }
  g.Observe({true, true, true, true}, feet);
  for (double x : {-1.0, 0.0, 0.7}) {
    for (double y : {-0.5, 0.3}) {
      EXPECT_NEAR(g.Height(x, y), Plane(x, y), 1e-12);
      EXPECT_NEAR(g.FootHeight(x, y), Plane(x, y) + 0.015, 1e-12);
    }
  }
}

TEST(GroundPlaneTest, FeetInTheAirAreIgnoredAndALineGivesTheMeanHeight) {
  GroundPlane g;
  g.Reset(RobotState{});  // all four feet at the origin, z = 0
  LegVectors feet;
  for (int leg = 0; leg < kNumLegs; ++leg) feet[leg] = Vec3(0.1 * leg, 0.0, 0.3 + 0.1 * leg);
  // only FR and FL are down, and the two latest contacts per leg lie on one line
  g.Observe({true, true, false, false}, feet);
  const double mean = (0.3 + 0.4 + 0.0 + 0.0) / 4.0;
  EXPECT_NEAR(g.Height(5.0, -3.0), mean, 1e-12);
}

}  // namespace
}  // namespace mmc::control
