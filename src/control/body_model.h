// The single rigid body a planner believes the robot to be: what the convex MPC plans
// with and what a model-based compensator (L1-adaptive control) predicts with.
#pragma once

#include "common/types.h"

namespace mmc::control {

struct BodyModel {
  double mass_kg = 9.0;
  Vec3 inertia_B = Vec3(0.07, 0.26, 0.242);  // diagonal, kg m^2
  Vec3 com_B = Vec3::Zero();    // the COM in the body frame, m
  double height_m = 0.29;       // the body origin's height reference above the ground, m
  double mu = 0.4;              // friction coefficient of the pyramid
};

}  // namespace mmc::control
