// L1-adaptive force control on the MPC's rigid body, after Sombolestan, Chen and Nguyen
// ("Adaptive force-based control for legged robots", IROS 2021; and their adaptive MPC,
// arXiv 2307.04030). The body's velocity dynamics as the MPC models them, plus what the
// model misses:
//   dx/dt = f(x, u) + sigma,       x = (w_W, v_W) in R^6 (rad/s, m/s, world frame)
//   f     = ( I_W^-1 sum_i (p_WF_i - p_W) x f_i ,  sum_i f_i / m + g )
// with f_i the force on the robot at stance foot i that the stack commands (W, N), p_W the
// COM (p_WB + R_WB c_B), and m, I_W = Rz(yaw) I_B Rz^T, c_B the MPC's nominal body. sigma
// (rad/s^2, m/s^2) lumps an unknown load, the legs' own dynamics and force-tracking error.
// Every period T, with A_s = -a_s I and xt = xh - x the prediction error:
//   predictor    xh_{k+1} = xh_k + T (f(x_k, u_k) + sh_k + A_s xt_k)
//   adaptation   sh_k = -Phi(T)^-1 e^{A_s T} xt_k,  Phi(T) = A_s^-1 (e^{A_s T} - I)
//                (piecewise constant; per axis -a_s e^{-a_s T} / (1 - e^{-a_s T}) xt)
//   filter       sf_{k+1} = sf_k + (1 - e^{-w_c T}) (sh_k - sf_k),  C(s) = w_c / (s + w_c)
// The MPC's model then carries the acceleration sf, clamped: it plans forces as if the
// disturbance were known, which adds -M sf to the body wrench it must produce. A constant
// sigma is estimated as e^{-a_s T} sigma (the law's one-step lag).
#pragma once

#include "common/config.h"
#include "control/controller.h"

namespace mmc::compensators {

using Vec6 = Eigen::Matrix<double, 6, 1>;

struct L1AdaptiveParams {
  bool enabled = false;
  double period_s = 0.002;             // T: the control period
  // chosen by experiments/sweeps/gains/l1_adaptive.yaml (docs/RESULTS.md): of the points within
  // 0.05 deg of the best steady lean, the one with the smallest peaks in the payload step
  double predictor_pole_per_s = 5.0;   // a_s
  double cutoff_angular_hz = 3.0;      // w_c / 2 pi, for the rotational rows
  double cutoff_linear_hz = 1.0;       // w_c / 2 pi, for the translational rows
  double limit_angular_radps2 = 20.0;  // the largest compensated |sf| per axis
  double limit_linear_mps2 = 5.0;
  // compensate the translational rows too; the sweep found the lean larger
  // with them (they carry the load's weight into the MPC's height task)
  bool adapt_linear = false;

  template <class V>
  void Visit(V& v) {
    v("enabled", enabled);
    v("period_s", period_s, Range{1e-4, 0.1}, kRateSecond);
    v("predictor_pole_per_s", predictor_pole_per_s, Range{0.1, 1e4}, kPerSecond);
    v("cutoff_angular_hz", cutoff_angular_hz, Range{0.01, 100.0}, kHertz);
    v("cutoff_linear_hz", cutoff_linear_hz, Range{0.01, 100.0}, kHertz);
    v("limit_angular_radps2", limit_angular_radps2, Range{0.0, 1e3}, kRadianPerSecondSquared);
    v("limit_linear_mps2", limit_linear_mps2, Range{0.0, 100.0}, kMeterPerSecondSquared);
    v("adapt_linear", adapt_linear);
  }
};

class L1Adaptive final : public control::WithState<L1Adaptive, control::Compensator> {
 public:
  explicit L1Adaptive(const L1AdaptiveParams& params);

  const char* name() const override { return "l1_adaptive"; }
  void Reset(const RobotState& s) override;
  double period_s() const override { return params_.period_s; }
  // Needs context.body and context.f_W.
  void Update(const RobotState& estimate, const control::CompensatorContext& context,
              control::CompensatorOutput* out) override;
  std::unique_ptr<control::Compensator> Clone() const override { return std::make_unique<L1Adaptive>(*this); }

  // f(x, u): the nominal model's (dw/dt, dv/dt) for the forces f_W on the stance feet.
  static Vec6 NominalAcceleration(const RobotState& s, const control::BodyModel& body,
                                  const LegVectors& f_W, const std::array<bool, kNumLegs>& stance);

  const Vec6& prediction() const { return x_hat_; }      // xh: (w_W, v_W)
  const Vec6& estimate() const { return sigma_f_; }         // sf, before the clamp

  template <class A>
  void State(A& ar) {
    ar(x_hat_)(sigma_hat_)(sigma_f_);
  }

 private:
  static Vec6 Measured(const RobotState& s);

  // constant after construction
  L1AdaptiveParams params_;
  double adapt_gain_ = 0.0;     // Phi^-1 e^{A_s T}, per axis
  Vec6 filter_step_ = Vec6::Zero();  // 1 - e^{-w_c T}, per row
  Vec6 limit_ = Vec6::Zero();
  // state
  Vec6 x_hat_ = Vec6::Zero();
  Vec6 sigma_hat_ = Vec6::Zero();
  Vec6 sigma_f_ = Vec6::Zero();
};

}  // namespace mmc::compensators
