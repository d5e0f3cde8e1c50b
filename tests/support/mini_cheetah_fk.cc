#include "support/mini_cheetah_fk.h"

#include <cmath>


namespace mmc::support {

Vec3 AbadPositionInBody(int leg) {
  return {LegFront(leg) * LegGeometry::kAbadX, LegSide(leg) * LegGeometry::kAbadY, 0.0};
}

Vec3 FootPositionInAbad(int leg, const Vec3& q) {
  using G = LegGeometry;
  const double s = LegSide(leg);
  const double reach = G::kL2 * std::cos(q[1]) + G::kL3 * std::cos(q[1] + q[2]);
  const double lateral = (G::kL1 + G::kL4) * s;
  return {G::kL3 * std::sin(q[1] + q[2]) + G::kL2 * std::sin(q[1]),
          lateral * std::cos(q[0]) + std::sin(q[0]) * reach,
          lateral * std::sin(q[0]) - std::cos(q[0]) * reach};
}

Vec3 FootPositionInBody(int leg, const Vec3& q) {
  return AbadPositionInBody(leg) + FootPositionInAbad(leg, q);
}

Mat3 FootJacobianInBody(int leg, const Vec3& q) {
  using G = LegGeometry;
  const double s = LegSide(leg);
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  const double s23 = std::sin(q[1] + q[2]), c23 = std::cos(q[1] + q[2]);
  const double reach = G::kL2 * c2 + G::kL3 * c23;          // d(reach)/dq2 = -(l2 s2 + l3 s23)
  const double lateral = (G::kL1 + G::kL4) * s;
  Mat3 J;
  J(0, 0) = 0.0;
  J(0, 1) = G::kL3 * c23 + G::kL2 * c2;
  J(0, 2) = G::kL3 * c23;
  J(1, 0) = -lateral * s1 + c1 * reach;
  J(1, 1) = -s1 * (G::kL2 * s2 + G::kL3 * s23);
  J(1, 2) = -s1 * G::kL3 * s23;
  J(2, 0) = lateral * c1 + s1 * reach;
  J(2, 1) = c1 * (G::kL2 * s2 + G::kL3 * s23);
  J(2, 2) = c1 * G::kL3 * s23;
  return J;
}

}  // namespace mmc::support
