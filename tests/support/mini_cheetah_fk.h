// Closed-form leg kinematics of the Mini Cheetah (docs/MODEL.md): a test oracle for the
// MJCF and for the robot description's generic leg chains. Never used by the controller.
#pragma once

#include "common/types.h"

namespace mmc::support {

struct LegGeometry {
  static constexpr double kAbadX = 0.19;    // m, ab/ad joint from body COM, x
  static constexpr double kAbadY = 0.049;   // m, ab/ad joint from body COM, |y|
  static constexpr double kL1 = 0.062;      // m, ab/ad to hip, lateral
  static constexpr double kL2 = 0.209;      // m, thigh
  static constexpr double kL3 = 0.195;      // m, shank
  static constexpr double kL4 = 0.004;      // m, extra lateral foot offset
};

// Ab/ad joint position in B, m.
Vec3 AbadPositionInBody(int leg);

// Foot position in the ab/ad frame (body-aligned, at the ab/ad joint), m, for joint
// angles q = (q1 abad, q2 hip, q3 knee), rad:
//   p_x = l3 sin(q2 + q3) + l2 sin q2
//   p_y = (l1 + l4) s cos q1 + sin q1 (l2 cos q2 + l3 cos(q2 + q3))
//   p_z = (l1 + l4) s sin q1 - cos q1 (l2 cos q2 + l3 cos(q2 + q3))
// with s the leg's side (-1 right, +1 left).
Vec3 FootPositionInAbad(int leg, const Vec3& q);

// Foot position in B: AbadPositionInBody + FootPositionInAbad.
Vec3 FootPositionInBody(int leg, const Vec3& q);

// The leg Jacobian d p_BF / d q (3 x 3) of FootPositionInBody, in B: the foot's velocity
// relative to the body is J qd, and a force f at the foot (in B) maps to J^T f.
Mat3 FootJacobianInBody(int leg, const Vec3& q);

// -1 for right legs (FR, HR), +1 for left legs.
inline double LegSide(int leg) { return (leg == kFR || leg == kHR) ? -1.0 : 1.0; }
// +1 for front legs, -1 for hind legs.
inline double LegFront(int leg) { return leg <= kFL ? 1.0 : -1.0; }

}  // namespace mmc::support
