#include "compensators/l1_adaptive/l1_adaptive.h"

#include <cmath>

#include "common/rotation.h"

namespace mmc::compensators {

L1Adaptive::L1Adaptive(const L1AdaptiveParams& params) : params_(params) {
  CheckParams(params_, "l1_adaptive");
  const double aT = params_.predictor_pole_per_s * params_.period_s;
  adapt_gain_ = params_.predictor_pole_per_s * std::exp(-aT) / (1.0 - std::exp(-aT));
  const double two_pi_T = 2.0 * M_PI * params_.period_s;
  filter_step_.head<3>().setConstant(1.0 - std::exp(-params_.cutoff_angular_hz * two_pi_T));
  filter_step_.tail<3>().setConstant(params_.adapt_linear
                                         ? 1.0 - std::exp(-params_.cutoff_linear_hz * two_pi_T)
                                         : 0.0);
  limit_.head<3>().setConstant(params_.limit_angular_radps2);
  limit_.tail<3>().setConstant(params_.limit_linear_mps2);
}

Vec6 L1Adaptive::Measured(const RobotState& s) {
  Vec6 x;
  x << s.w_WB, s.v_WB;
  return x;
}

void L1Adaptive::Reset(const RobotState& s) {
  x_hat_ = Measured(s);
  sigma_hat_.setZero();
  sigma_f_.setZero();
}

Vec6 L1Adaptive::NominalAcceleration(const RobotState& s, const control::BodyModel& body,
                                     const LegVectors& f_W,
                                     const std::array<bool, kNumLegs>& stance) {
  const Mat3 Rz = Eigen::AngleAxisd(s.rpy.z(), Vec3::UnitZ()).toRotationMatrix();
  const Mat3 I_W = Rz * body.inertia_B.asDiagonal() * Rz.transpose();
  const Vec3 p_com = s.p_WB + s.R_WB * body.com_B;
  Vec3 torque = Vec3::Zero(), force = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!stance[leg]) continue;
    torque += (s.p_WF[leg] - p_com).cross(f_W[leg]);
    force += f_W[leg];
  }
  Vec6 a;
  a << I_W.ldlt().solve(torque), force / body.mass_kg + Vec3(0.0, 0.0, -kGravity);
  return a;
}

void L1Adaptive::Update(const RobotState& s, const control::CompensatorContext& context,
                        control::CompensatorOutput* out) {
  const Vec6 x = Measured(s);
  const Vec6 x_err = x_hat_ - x;
  sigma_hat_ = -adapt_gain_ * x_err;
  sigma_f_ += filter_step_.cwiseProduct(sigma_hat_ - sigma_f_);
  const Vec6 f = NominalAcceleration(s, *context.body, context.f_W, context.stance);
  x_hat_ += params_.period_s * (f + sigma_hat_ - params_.predictor_pole_per_s * x_err);
  const Vec6 applied = sigma_f_.cwiseMax(-limit_).cwiseMin(limit_);
  out->SetZero();
  out->dw_dt_W = applied.head<3>();
  out->dv_dt_W = applied.tail<3>();
}

}  // namespace mmc::compensators
