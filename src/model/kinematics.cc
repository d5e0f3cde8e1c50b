#include "model/kinematics.h"

#include <cmath>

namespace mmc::model {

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

}  // namespace mmc::model
