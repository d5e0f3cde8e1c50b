#include "control/compensation/compensator_stack.h"

#include <algorithm>

#include "common/config.h"

namespace mmc::control {

bool CompensatorOutput::AllFinite() const {
  return std::all_of(f_B.begin(), f_B.end(), [](const Vec3& f) { return f.allFinite(); }) &&
         rpy_ref_offset.allFinite() && dw_dt_W.allFinite() && dv_dt_W.allFinite();
}

CompensatorStack::CompensatorStack(std::vector<std::unique_ptr<Compensator>> compensators,
                                   const CompensationLimits& limits, double physics_dt_s)
    : limits_(limits), dt_s_(physics_dt_s) {
  CheckValue("compensation limits", "max_force_n", limits.max_force_n, Range{0.0, 1e9});
  CheckValue("compensation limits", "max_force_rate_n_per_s", limits.max_force_rate_n_per_s, Range{0.0, 1e12});
  for (auto& c : compensators) {
    const Rate rate(std::string(c->name()) + " period", c->period_s(), physics_dt_s);
    running_.push_back(Running{std::move(c), rate, {}});
  }
}

CompensatorStack::CompensatorStack(const CompensatorStack& o)
    : limits_(o.limits_), dt_s_(o.dt_s_), sum_(o.sum_), applied_(o.applied_), counts_(o.counts_) {
  for (const Running& c : o.running_) running_.push_back(Running{c.comp->Clone(), c.rate, c.out});
}

CompensatorStack& CompensatorStack::operator=(const CompensatorStack& o) {
  if (this == &o) return *this;
  limits_ = o.limits_;
  dt_s_ = o.dt_s_;
  running_.clear();
  for (const Running& c : o.running_) running_.push_back(Running{c.comp->Clone(), c.rate, c.out});
  sum_ = o.sum_;
  applied_ = o.applied_;
  counts_ = o.counts_;
  return *this;
}

void CompensatorStack::Reset(const RobotState& s) {
  for (Running& c : running_) {
    c.comp->Reset(s);
    c.out.SetZero();
  }
  sum_.SetZero();
  applied_.SetZero();
  counts_ = SafetyCounts{};
}

const CompensatorOutput& CompensatorStack::Update(const Tick& now, const RobotState& estimate,
                                                  const CompensatorContext& context) {
  sum_.SetZero();
  for (Running& c : running_) {
    if (now.Due(c.rate)) c.comp->Update(estimate, context, &c.out);
    sum_ += c.out;
  }
  Limit(sum_);
  return applied_;
}

void CompensatorStack::Limit(const CompensatorOutput& sum) {
  if (!sum.AllFinite()) {
    ++counts_.non_finite;
    applied_.SetZero();
    return;
  }
  applied_.rpy_ref_offset = sum.rpy_ref_offset;
  applied_.dw_dt_W = sum.dw_dt_W;
  applied_.dv_dt_W = sum.dv_dt_W;
  bool clamped = false, limited = false;
  const double max_step = limits_.max_force_rate_n_per_s * dt_s_;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Vec3 target = sum.f_B[leg];
    const double norm = target.norm();
    if (norm > limits_.max_force_n) {
      target *= limits_.max_force_n / norm;
      clamped = true;
    }
    Vec3& f = applied_.f_B[leg];
    const Vec3 d = target - f;
    const double step = d.norm();
    if (step > max_step) {
      f += d * (max_step / step);
      limited = true;
    } else {
      f = target;
    }
  }
  counts_.norm_clamped += clamped;
  counts_.rate_limited += limited;
}

std::string CompensatorStack::NonFinite() const {
  for (const Running& c : running_) {
    if (!c.out.AllFinite()) return std::string("compensator ") + c.comp->name();
  }
  return "";
}

}  // namespace mmc::control
