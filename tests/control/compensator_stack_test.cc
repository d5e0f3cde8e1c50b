// The compensators' sum and its safety stage: each compensator at its own rate, and the
// norm, rate and non-finite limits on what reaches the legs.
#include "control/compensation/compensator_stack.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mmc::control {
namespace {

constexpr double kDt = 0.001;

// Outputs whatever the test sets, at a given period; counts its updates.
class Scripted final : public WithState<Scripted, Compensator> {
 public:
  Scripted(double period_s, CompensatorOutput* next, int* updates)
      : period_s_(period_s), next_(next), updates_(updates) {}
  const char* name() const override { return "scripted"; }
  void Reset(const RobotState&) override {}
  double period_s() const override { return period_s_; }
  void Update(const RobotState&, const CompensatorContext&, CompensatorOutput* out) override {
    *out = *next_;
    ++*updates_;
  }
  std::unique_ptr<Compensator> Clone() const override { return std::make_unique<Scripted>(*this); }
  template <class A>
  void State(A&) {}

 private:
  double period_s_;
  CompensatorOutput* next_;
  int* updates_;
};

struct Fixture {
  CompensatorOutput next;
  int updates = 0;
  CompensatorStack stack;

  Fixture(double period_s, CompensationLimits limits) : stack(Make(period_s, limits)) {}
  CompensatorStack Make(double period_s, CompensationLimits limits) {
    std::vector<std::unique_ptr<Compensator>> c;
    c.push_back(std::make_unique<Scripted>(period_s, &next, &updates));
    return CompensatorStack(std::move(c), limits, kDt);
  }
  const CompensatorOutput& Step(std::int64_t i) {
    return stack.Update({i, i * kDt}, RobotState{}, CompensatorContext{});
  }
};

TEST(CompensatorStackTest, EachCompensatorRunsAtItsRateAndItsOutputIsHeld) {
  Fixture f(0.004, {100.0, 1e9});
  f.next.f_B[kFL] = Vec3(1.0, 2.0, 3.0);
  for (std::int64_t i = 0; i < 10; ++i) f.Step(i);
  EXPECT_EQ(f.updates, 3);  // ticks 0, 4, 8
  f.next.f_B[kFL] = Vec3(9.0, 9.0, 9.0);
  EXPECT_EQ(f.Step(10).f_B[kFL], Vec3(1.0, 2.0, 3.0));  // held until tick 12
  EXPECT_EQ(f.Step(12).f_B[kFL], Vec3(9.0, 9.0, 9.0));
}

TEST(CompensatorStackTest, WithinTheLimitsTheSumPassesUntouched) {
  Fixture f(kDt, {100.0, 1e6});
  f.next.f_B[kHR] = Vec3(-3.0, 0.25, 40.0);
  f.next.rpy_ref_offset = Vec3(0.01, -0.02, 0.0);
  const CompensatorOutput& out = f.Step(0);
  EXPECT_EQ(out.f_B[kHR], f.next.f_B[kHR]);
  EXPECT_EQ(out.rpy_ref_offset, f.next.rpy_ref_offset);
  EXPECT_EQ(f.stack.counts().norm_clamped + f.stack.counts().rate_limited, 0);
}

TEST(CompensatorStackTest, TheNormOfEachLegsForceIsClampedToTheLimit) {
  Fixture f(kDt, {80.0, 1e9});
  f.next.f_B[kFR] = Vec3(300.0, 0.0, 400.0);  // 500 N: ten times what a map would ask
  f.next.f_B[kHL] = Vec3(0.0, 30.0, 0.0);
  const CompensatorOutput& out = f.Step(0);
  EXPECT_NEAR(out.f_B[kFR].norm(), 80.0, 1e-12);
  EXPECT_NEAR(out.f_B[kFR].x() / out.f_B[kFR].z(), 0.75, 1e-12);  // the direction kept
  EXPECT_EQ(out.f_B[kHL], Vec3(0.0, 30.0, 0.0));
  EXPECT_EQ(f.stack.counts().norm_clamped, 1);
}

TEST(CompensatorStackTest, AForceStepRisesAtTheRateLimit) {
  Fixture f(kDt, {1000.0, 2000.0});  // 2 N per 1 ms step
  f.next.f_B[kFL] = Vec3(0.0, 0.0, 10.0);
  for (std::int64_t i = 0; i < 3; ++i) f.Step(i);
  EXPECT_NEAR(f.stack.applied().f_B[kFL].z(), 6.0, 1e-12);
  for (std::int64_t i = 3; i < 10; ++i) f.Step(i);
  EXPECT_EQ(f.stack.applied().f_B[kFL].z(), 10.0);
  EXPECT_EQ(f.stack.counts().rate_limited, 4);  // steps 0-3 limited; step 4 lands on 10
}

TEST(CompensatorStackTest, ANonFiniteSumIsZeroedAndCounted) {
  Fixture f(kDt, {100.0, 1e9});
  f.next.f_B[kFR] = Vec3(5.0, 0.0, 0.0);
  f.Step(0);
  f.next.dw_dt_W.x() = NAN;
  const CompensatorOutput& out = f.Step(1);
  EXPECT_EQ(out.f_B[kFR], Vec3::Zero());
  EXPECT_EQ(out.dw_dt_W, Vec3::Zero());
  EXPECT_EQ(f.stack.counts().non_finite, 1);
  EXPECT_EQ(f.stack.NonFinite(), "compensator scripted");
}

}  // namespace
}  // namespace mmc::control
