// MIT's speed-gated roll/pitch integral, as their Mini Cheetah MPC has it: a baseline.
// Every period dt, with v the body velocity in the yaw frame:
//   I_pitch += dt (0 - pitch) / v_x   when |v_x| > min_vx,   clamped to +-limit
//   I_roll  += dt (0 - roll)  / v_y   when |v_y| > min_vy,   clamped to +-limit
// and the MPC's orientation reference is offset by (v_y I_roll, v_x I_pitch, 0). The
// correction scales with speed: in place it does nothing, by design.
#pragma once

#include "common/config.h"
#include "control/controller.h"

namespace mmc::compensators {

struct MitIntegralParams {
  bool enabled = false;
  double period_s = 0.026;       // MIT runs it with the MPC
  double limit = 0.25;           // rad s / m
  double min_vx_mps = 0.2;
  double min_vy_mps = 0.1;

  template <class V>
  void Visit(V& v) {
    v("enabled", enabled);
    v("period_s", period_s, Range{1e-4, 1.0}, kRateSecond);
    v("limit", limit, Range{0.0, 1.0}, kSecondPerMeter);
    v("min_vx_mps", min_vx_mps, Range{0.0, 10.0}, kMeterPerSecond);
    v("min_vy_mps", min_vy_mps, Range{0.0, 10.0}, kMeterPerSecond);
  }
};

class MitIntegral final : public control::WithState<MitIntegral, control::Compensator> {
 public:
  explicit MitIntegral(const MitIntegralParams& params);

  const char* name() const override { return "mit_integral"; }
  void Reset(const RobotState&) override {
    roll_int_ = pitch_int_ = 0.0;
    offset_.setZero();
  }
  double period_s() const override { return params_.period_s; }
  void Update(const RobotState& estimate, const control::CompensatorContext& context,
              control::CompensatorOutput* out) override;
  std::unique_ptr<control::Compensator> Clone() const override { return std::make_unique<MitIntegral>(*this); }

  // The integrals (roll, pitch), rad s / m, and the reference offset of the last update, rad.
  double roll_integral() const { return roll_int_; }
  double pitch_integral() const { return pitch_int_; }
  const Vec3& offset() const { return offset_; }

  template <class A>
  void State(A& ar) {
    ar(roll_int_)(pitch_int_)(offset_);
  }

 private:
  MitIntegralParams params_;
  double roll_int_ = 0.0, pitch_int_ = 0.0;
  Vec3 offset_ = Vec3::Zero();
};

}  // namespace mmc::compensators
