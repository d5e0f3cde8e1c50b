#include "control/estimator/ground_plane.h"

#include <Eigen/Dense>

namespace mmc::control {

void GroundPlane::Reset(const RobotState& s) {
  contacts_ = s.p_WF;
  Fit();
}

void GroundPlane::Observe(const std::array<bool, kNumLegs>& standing, const LegVectors& p_WF) {
  bool any = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!standing[leg]) continue;
    contacts_[leg] = p_WF[leg];
    any = true;
  }
  if (any) Fit();
}

void GroundPlane::Fit() {
  Eigen::Matrix<double, kNumLegs, 3> A;
  Eigen::Matrix<double, kNumLegs, 1> z;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    A.row(leg) << 1.0, contacts_[leg].x(), contacts_[leg].y();
    z[leg] = contacts_[leg].z() - foot_radius_m_;
  }
  const Mat3 AtA = A.transpose() * A;
  if (std::abs(AtA.determinant()) < 1e-8) {
    coef_ = Vec3(z.mean(), 0.0, 0.0);
  } else {
    coef_ = AtA.ldlt().solve(A.transpose() * z);
  }
}

}  // namespace mmc::control
