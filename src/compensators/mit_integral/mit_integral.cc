#include "compensators/mit_integral/mit_integral.h"

#include <algorithm>
#include <cmath>

namespace mmc::compensators {

MitIntegral::MitIntegral(const MitIntegralParams& params) : params_(params) {
  CheckParams(params_, "mit_integral");
}

void MitIntegral::Update(const RobotState& s, const control::CompensatorContext&, control::CompensatorOutput* out) {
  const double dt = params_.period_s;
  const Mat3 Rz = Eigen::AngleAxisd(s.rpy.z(), Vec3::UnitZ()).toRotationMatrix();
  const Vec3 v = Rz.transpose() * s.v_WB;
  if (std::abs(v.x()) > params_.min_vx_mps) pitch_int_ += dt * (0.0 - s.rpy.y()) / v.x();
  if (std::abs(v.y()) > params_.min_vy_mps) roll_int_ += dt * (0.0 - s.rpy.x()) / v.y();
  pitch_int_ = std::clamp(pitch_int_, -params_.limit, params_.limit);
  roll_int_ = std::clamp(roll_int_, -params_.limit, params_.limit);
  offset_ = Vec3(v.y() * roll_int_, v.x() * pitch_int_, 0.0);
  out->SetZero();
  out->rpy_ref_offset = offset_;
}

}  // namespace mmc::compensators
