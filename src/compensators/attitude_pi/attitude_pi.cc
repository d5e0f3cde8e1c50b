#include "compensators/attitude_pi/attitude_pi.h"

#include <algorithm>
#include <cmath>

namespace mmc::compensators {

AttitudePi::AttitudePi(const AttitudePiParams& params) : params_(params) {
  CheckParams(params_, "attitude_pi");
  limit_rad_ = params_.limit_deg / kDegPerRad;
}

void AttitudePi::Update(const RobotState& s, const control::CompensatorContext&, control::CompensatorOutput* out) {
  const Eigen::Vector2d e(s.rpy.x() - params_.roll_ref_deg / kDegPerRad,
                          s.rpy.y() - params_.pitch_ref_deg / kDegPerRad);
  Eigen::Vector2d u;
  for (int k = 0; k < 2; ++k) {
    const double z = z_[k] + params_.period_s * e[k];
    const double u_try = -(params_.kp * e[k] + params_.ki_per_s * z);
    // conditional integration: while the output saturates, the integral may only shrink
    if (std::abs(u_try) <= limit_rad_ || std::abs(z) < std::abs(z_[k])) z_[k] = z;
    u[k] = std::clamp(-(params_.kp * e[k] + params_.ki_per_s * z_[k]), -limit_rad_, limit_rad_);
  }
  offset_ = Vec3(u[0], u[1], 0.0);
  out->SetZero();
  out->rpy_ref_offset = offset_;
}

}  // namespace mmc::compensators
