// The locomotion controller's tick: compensators reach the legs and the MPC in causal
// order, and a clone is an independent controller.
#include "control/locomotion/locomotion.h"

#include <gtest/gtest.h>

#include "common/rotation.h"
#include "support/mini_cheetah_fk.h"
#include "support/robot.h"

namespace mmc::control {
namespace {

constexpr double kDt = 0.0005;

// A compensator with a constant output, at the physics rate; it has no state.
class Constant final : public WithState<Constant, Compensator> {
 public:
  explicit Constant(CompensatorOutput out) : out_(out) {}
  const char* name() const override { return "constant"; }
  void Reset(const RobotState&) override {}
  double period_s() const override { return kDt; }
  void Update(const RobotState&, const CompensatorContext& c, CompensatorOutput* out) override {
    ASSERT_GT(c.gait_period_s, 0.0);
    *out = out_;
  }
  std::unique_ptr<Compensator> Clone() const override { return std::make_unique<Constant>(*this); }
  template <class A>
  void State(A&) {}

 private:
  CompensatorOutput out_;
};

std::unique_ptr<LocomotionController> Make(std::vector<std::unique_ptr<Compensator>> comp = {}) {
  const auto& mc = support::MiniCheetah();
  auto c = std::make_unique<LocomotionController>(
      mc.model.get(), mc.robot, LocomotionParams{}, BodyModelFor(mc.robot, 0.4),
      CompensatorStack(std::move(comp), CompensationLimitsFor(mc.robot), kDt), kDt);
  return c;
}

RobotState Standing() {
  return support::StateAt(support::MiniCheetah().robot, Vec3(0.0, -0.8, 1.6), Vec3(0.0, 0.0, 0.29));
}

TEST(LocomotionTickTest, ACompensatorsForceReachesTheStanceLegsInTheSameTick) {
  CompensatorOutput push;
  for (auto& f : push.f_B) f = Vec3(0.0, 0.0, -20.0);
  std::vector<std::unique_ptr<Compensator>> comp;
  comp.push_back(std::make_unique<Constant>(push));
  auto plain = Make(), pushed = Make(std::move(comp));
  const RobotState s = Standing();
  plain->Reset(s);
  pushed->Reset(s);
  // at t = 0.1 s of a trot FR and HL are in stance
  Vec12 a, b;
  for (std::int64_t i = 0; i <= 200; ++i) {
    RobotState si = s;
    si.time_s = i * kDt;
    a = plain->Update({i, si.time_s}, si);
    b = pushed->Update({i, si.time_s}, si);
  }
  ASSERT_TRUE(pushed->gait_phase().stance(kFR));
  ASSERT_FALSE(pushed->gait_phase().stance(kFL));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 d = (b - a).segment<3>(3 * leg);
    const Vec3 want = pushed->gait_phase().stance(leg)
                          ? Vec3(support::FootJacobianInBody(leg, s.q.segment<3>(3 * leg)).transpose() * push.f_B[leg])
                          : Vec3::Zero();
    EXPECT_LT((d - want).norm(), 1e-9) << leg;
  }
}

TEST(LocomotionTickTest, AReferenceOffsetReachesTheNextMpcSolve) {
  CompensatorOutput tilt;
  tilt.rpy_ref_offset = Vec3(0.0, -0.05, 0.0);
  std::vector<std::unique_ptr<Compensator>> comp;
  comp.push_back(std::make_unique<Constant>(tilt));
  auto c = Make(std::move(comp));
  RobotState s = Standing();
  c->Reset(s);
  c->Update({0, 0.0}, s);  // the MPC runs before the compensators: no offset yet
  EXPECT_EQ(c->mpc().reference(0)[1], 0.0);
  for (std::int64_t i = 1; i <= 52; ++i) {
    s.time_s = i * kDt;
    c->Update({i, s.time_s}, s);
  }
  EXPECT_EQ(c->mpc().reference(0)[1], -0.05);  // the next solve, 26 ms later
}

TEST(LocomotionTickTest, AClonedControllerRunsOnItsOwn) {
  auto original = Make();
  RobotState s = Standing();
  original->Reset(s);
  auto tick = [&](Controller& c, std::int64_t i, double lean) {
    RobotState si = s;
    si.time_s = i * kDt;
    si.rpy.y() = lean;
    si.R_WB = RotationFromRpy(si.rpy);
    si.q_WB = Quat(si.R_WB);
    return c.Update({i, si.time_s}, si);
  };
  for (std::int64_t i = 0; i < 300; ++i) tick(*original, i, 0.01);
  auto clone = original->Clone();
  // the clone is driven elsewhere for a while: the original must not notice
  auto reference = original->Clone();
  for (std::int64_t i = 300; i < 400; ++i) tick(*clone, i, -0.03);
  for (std::int64_t i = 300; i < 600; ++i) {
    const Vec12 a = tick(*original, i, 0.01), b = tick(*reference, i, 0.01);
    ASSERT_EQ(a, b) << i;
  }
}

}  // namespace
}  // namespace mmc::control
