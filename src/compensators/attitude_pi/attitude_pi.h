// An attitude PI in the MPC's orientation reference: the baseline a control engineer
// tries first on a constant bias. Every period dt, with the errors
// e = (roll - roll_ref, pitch - pitch_ref) in rad:
//   z_k = z_{k-1} + dt e_k      unless u would saturate and |z| grow (conditional
//                               integration: the anti-windup)
//   u   = -(kp e + ki z),       clamped to +-limit per axis
// and the MPC's roll/pitch reference is offset by u. Unlike MIT's integral it acts at any
// speed, in place too. Units: kp 1, ki 1/s, z rad s, limit rad.
#pragma once

#include "common/config.h"
#include "control/controller.h"

namespace mmc::compensators {

struct AttitudePiParams {
  bool enabled = false;
  double period_s = 0.01;
  // chosen by experiments/sweeps/gains/attitude_pi.yaml (docs/RESULTS.md): the fastest to settle after
  // the payload step of the gains that leave the paper's scenarios within 0.1 deg
  double kp = 0.5;
  double ki_per_s = 2.0;
  double limit_deg = 10.0;       // the largest reference offset, per axis
  double roll_ref_deg = 0.0;
  double pitch_ref_deg = 0.0;

  template <class V>
  void Visit(V& v) {
    v("enabled", enabled);
    v("period_s", period_s, Range{1e-4, 1.0}, kRateSecond);
    v("kp", kp, Range{0.0, 10.0}, kUnitless);
    v("ki_per_s", ki_per_s, Range{0.0, 100.0}, kPerSecond);
    v("limit_deg", limit_deg, Range{0.0, 45.0}, kDegree);
    v("roll_ref_deg", roll_ref_deg, Range{-45.0, 45.0}, kDegree);
    v("pitch_ref_deg", pitch_ref_deg, Range{-45.0, 45.0}, kDegree);
  }
};

class AttitudePi final : public control::WithState<AttitudePi, control::Compensator> {
 public:
  explicit AttitudePi(const AttitudePiParams& params);

  const char* name() const override { return "attitude_pi"; }
  void Reset(const RobotState&) override {
    z_.setZero();
    offset_.setZero();
  }
  double period_s() const override { return params_.period_s; }
  void Update(const RobotState& estimate, const control::CompensatorContext& context,
              control::CompensatorOutput* out) override;
  std::unique_ptr<control::Compensator> Clone() const override { return std::make_unique<AttitudePi>(*this); }

  // The integral of (roll, pitch) error, rad s.
  const Eigen::Vector2d& integral() const { return z_; }
  // The reference offset of the last update, rad.
  const Vec3& offset() const { return offset_; }

  template <class A>
  void State(A& ar) {
    ar(z_)(offset_);
  }

 private:
  AttitudePiParams params_;
  double limit_rad_ = 0.0;
  Eigen::Vector2d z_ = Eigen::Vector2d::Zero();
  Vec3 offset_ = Vec3::Zero();
};

}  // namespace mmc::compensators
