// A constant force per stance leg: the simplest feed-forward beside the stack, and a probe
// of what a force pattern alone does to the attitude (docs/ROCKING.md). Every period, each
// leg gets f_B (the force its foot applies to the ground, in B, N; used in stance only),
// projected for the feet in stance onto the forces that turn the body about the `keep`
// axes only (control/compensation/stance_projection.h), or as given with keep: none.
#pragma once

#include <array>
#include <memory>

#include "common/config.h"
#include "control/compensation/stance_projection.h"
#include "control/controller.h"

namespace mmc::compensators {

enum class KeepAxes { kNone, kRoll, kPitch, kRollPitch };
inline constexpr Names<KeepAxes, 4> kKeepAxesNames = {{{KeepAxes::kNone, "none"},
                                                       {KeepAxes::kRoll, "roll"},
                                                       {KeepAxes::kPitch, "pitch"},
                                                       {KeepAxes::kRollPitch, "roll_pitch"}}};

struct ConstantForceParams {
  bool enabled = false;
  double period_s = 0.002;
  // (f_x, f_y, f_z) of FR, FL, HR, HL, N
  std::array<double, 3 * kNumLegs> f_B_n = {};
  KeepAxes keep = KeepAxes::kNone;

  template <class V>
  void Visit(V& v) {
    v("enabled", enabled);
    v("period_s", period_s, Range{1e-5, 1.0}, kRateSecond);
    v("f_B_n", f_B_n, Range{-500.0, 500.0}, kNewton,
      Labels{"FR f_x", "FR f_y", "FR f_z", "FL f_x", "FL f_y", "FL f_z", "HR f_x", "HR f_y", "HR f_z", "HL f_x",
             "HL f_y", "HL f_z"});
    v("keep", keep, kKeepAxesNames);
  }
};

class ConstantForce final : public control::WithState<ConstantForce, control::Compensator> {
 public:
  explicit ConstantForce(const ConstantForceParams& params);

  const char* name() const override { return "constant_force"; }
  void Reset(const RobotState&) override { moment_B_.setZero(); }
  double period_s() const override { return params_.period_s; }
  void Update(const RobotState& estimate, const control::CompensatorContext& context,
              control::CompensatorOutput* out) override;
  std::unique_ptr<control::Compensator> Clone() const override { return std::make_unique<ConstantForce>(*this); }

  // The moment about the COM of the last update's stance forces (B, N m).
  const Vec3& moment_B() const { return moment_B_; }

  template <class A>
  void State(A& ar) {
    ar(moment_B_);
  }

 private:
  ConstantForceParams params_;
  LegVectors f_B_;
  Vec3 moment_B_ = Vec3::Zero();
};

}  // namespace mmc::compensators
