// L1-adaptive control on a toy rigid body: the MPC's nominal body standing on four feet,
// its velocities integrated finely (ten substeps per update) under the commanded forces
// and a disturbance the controller does not know.
#include "compensators/l1_adaptive/l1_adaptive.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mmc::compensators {
using control::BodyModel;
using control::CompensatorContext;
using control::CompensatorOutput;
namespace {

constexpr double kT = 0.002;

L1AdaptiveParams Params() {
  L1AdaptiveParams p;
  p.enabled = true;
  p.period_s = kT;
  p.predictor_pole_per_s = 5.0;
  p.cutoff_angular_hz = 2.0;
  p.cutoff_linear_hz = 2.0;
  p.limit_angular_radps2 = 100.0;
  p.limit_linear_mps2 = 100.0;
  p.adapt_linear = true;
  return p;
}

struct ToyBody {
  BodyModel body;
  RobotState s;
  std::array<bool, kNumLegs> all_stance{true, true, true, true};

  ToyBody() {
    s.p_WB = Vec3(0.0, 0.0, 0.29);
    const double x[4] = {0.19, 0.19, -0.19, -0.19}, y[4] = {-0.11, 0.11, -0.11, 0.11};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      s.p_WF[leg] = Vec3(x[leg], y[leg], 0.0);
    }
  }
  // Forces that vary in time: a weight share, a fore-aft swing and a lateral push.
  LegVectors Forces(double t) const {
    LegVectors f;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double front = leg < 2 ? 1.0 : -1.0, left = leg % 2 ? 1.0 : -1.0;
      f[leg] = Vec3(0.3 * std::sin(4.0 * t), 2.0 * left * std::cos(3.0 * t),
                    body.mass_kg * kGravity / 4 + 0.6 * front * std::sin(5.0 * t) +
                        0.2 * left * std::cos(2.0 * t));
    }
    return f;
  }
  // Advances the true body by kT under forces f and the disturbance sigma (dw/dt, dv/dt).
  void Step(const LegVectors& f, const Vec6& sigma) {
    const Mat3 I_inv = body.inertia_B.cwiseInverse().asDiagonal();
    for (int i = 0; i < 10; ++i) {
      Vec3 torque = Vec3::Zero(), force = Vec3::Zero();
      for (int leg = 0; leg < kNumLegs; ++leg) {
        torque += (s.p_WF[leg] - s.p_WB).cross(f[leg]);
        force += f[leg];
      }
      s.w_WB += kT / 10 * (I_inv * torque + sigma.head<3>());
      s.v_WB += kT / 10 * (force / body.mass_kg - kGravity * Vec3::UnitZ() + sigma.tail<3>());
    }
    s.time_s += kT;
  }
};

// Runs `steps` updates against a disturbance sigma(t); returns the last output.
template <class Sigma>
CompensatorOutput Drive(L1Adaptive* l1, ToyBody* toy, int steps, Sigma sigma) {
  CompensatorOutput out;
  for (int k = 0; k < steps; ++k) {
    CompensatorContext c;
    c.stance = toy->all_stance;
    c.body = &toy->body;
    c.f_W = toy->Forces(toy->s.time_s);
    l1->Update(toy->s, c, &out);
    toy->Step(c.f_W, sigma(toy->s.time_s));
  }
  return out;
}

TEST(L1AdaptiveTest, ThePredictorTracksAKnownPlant) {
  ToyBody toy;
  L1Adaptive l1(Params());
  l1.Reset(toy.s);
  Drive(&l1, &toy, 2000, [](double) { return Vec6::Zero(); });
  // the body's velocities swing by tenths of a m/s and rad/s; the nominal model is the
  // plant, so the prediction follows it to rounding and nothing is taken for a disturbance
  Vec6 x;
  x << toy.s.w_WB, toy.s.v_WB;
  EXPECT_GT(x.norm(), 0.3);
  EXPECT_LT((l1.prediction() - x).norm(), 1e-9);
  EXPECT_LT(l1.estimate().norm(), 1e-6);
}

TEST(L1AdaptiveTest, TheEstimateConvergesToAConstantDisturbance) {
  ToyBody toy;
  L1Adaptive l1(Params());
  l1.Reset(toy.s);
  Vec6 sigma;
  sigma << 0.5, -3.0, 0.2, 0.4, 0.0, -1.5;  // a nose-up torque, a push, a heavier body
  const CompensatorOutput out = Drive(&l1, &toy, 1500, [&](double) { return sigma; });
  // within the law's one-step lag e^{-a_s T} = 0.990, after 3 s (19 filter time constants)
  Vec6 applied;
  applied << out.dw_dt_W, out.dv_dt_W;
  EXPECT_LT((applied - sigma).norm(), 0.02 * sigma.norm());
  EXPECT_GT(applied.dot(sigma), 0.97 * sigma.squaredNorm());
}

// The amplitude of the filtered estimate over the raw disturbance, for a sine at f_hz.
double Gain(double f_hz) {
  ToyBody toy;
  L1Adaptive l1(Params());
  l1.Reset(toy.s);
  const auto sigma = [&](double t) {
    Vec6 s = Vec6::Zero();
    s[1] = std::sin(2.0 * M_PI * f_hz * t);
    return s;
  };
  const int settle = static_cast<int>(3.0 / kT), cycles = static_cast<int>(4.0 / f_hz / kT);
  Drive(&l1, &toy, settle, sigma);
  double peak = 0.0;
  for (int k = 0; k < cycles; ++k) {
    peak = std::max(peak, std::abs(Drive(&l1, &toy, 1, sigma).dw_dt_W.y()));
  }
  return peak;
}

TEST(L1AdaptiveTest, TheFilterHasTheBandwidthItsParametersSay) {
  // C(s) = w_c / (s + w_c) with w_c = 2 pi 2 Hz: |C| = 1/sqrt(2) at 2 Hz, 0.2 at 10 Hz
  EXPECT_NEAR(Gain(0.2), 1.0, 0.03);
  EXPECT_NEAR(Gain(2.0), 1.0 / std::sqrt(2.0), 0.03);
  EXPECT_NEAR(Gain(10.0), 1.0 / std::sqrt(26.0), 0.02);
}

TEST(L1AdaptiveTest, TheOutputIsClampedAndLinearAdaptationCanBeOff) {
  L1AdaptiveParams p = Params();
  p.limit_angular_radps2 = 1.0;
  p.adapt_linear = false;
  ToyBody toy;
  L1Adaptive l1(p);
  l1.Reset(toy.s);
  Vec6 sigma;
  sigma << 0.0, -3.0, 0.0, 0.0, 0.0, -1.5;
  const CompensatorOutput out = Drive(&l1, &toy, 1500, [&](double) { return sigma; });
  EXPECT_NEAR(out.dw_dt_W.y(), -1.0, 1e-12);
  EXPECT_EQ(out.dv_dt_W, Vec3::Zero());
  EXPECT_NEAR(l1.estimate()[1], -3.0, 0.06);  // the estimate itself is not clamped
}

}  // namespace
}  // namespace mmc::compensators
