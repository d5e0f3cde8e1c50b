// The plug-in of a compensator that offsets the planner's orientation reference (C has
// `const Vec3& offset() const`, rad): its roll and pitch offsets logged, in degrees, as
// NAME_roll_offset_deg and NAME_pitch_offset_deg, and their mean over the steady window
// in summary.json under NAME.
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "common/stats.h"
#include "compensators/plugin.h"

namespace mmc::compensators {

template <class C, class Derived>
class ReferenceOffsetPlugin : public PluginWithState<Derived> {
 public:
  template <class Params>
  explicit ReferenceOffsetPlugin(const Params& p) : owned_(std::make_unique<C>(p)), comp_(owned_.get()) {}

  const char* name() const override { return Derived::kSection; }
  std::unique_ptr<control::Compensator> TakeCompensator() override { return std::move(owned_); }
  std::vector<Column> Columns() const override {
    const std::string n = Derived::kSection;
    return {{n + "_roll_offset_deg", "deg", [this](const RobotState&) { return comp_->offset().x() * kDegPerRad; }},
            {n + "_pitch_offset_deg", "deg", [this](const RobotState&) { return comp_->offset().y() * kDegPerRad; }}};
  }
  void Observe(const StepView& v) override {
    if (!v.steady) return;
    roll_deg_.Add(comp_->offset().x() * kDegPerRad);
    pitch_deg_.Add(comp_->offset().y() * kDegPerRad);
  }
  void Summarize(nlohmann::json* j) const override {
    auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
    (*j)[Derived::kSection] = {{"steady_mean_roll_offset_deg", num(roll_deg_.mean())},
                               {"steady_mean_pitch_offset_deg", num(pitch_deg_.mean())},
                               {"steady_peak_abs_pitch_offset_deg", num(pitch_deg_.peak_abs())}};
  }
  template <class A>
  void State(A& ar) {
    ar(roll_deg_)(pitch_deg_);
  }

 protected:
  const C& compensator() const { return *comp_; }

 private:
  std::unique_ptr<C> owned_;
  const C* comp_;
  RunningStat roll_deg_, pitch_deg_;
};

}  // namespace mmc::compensators
