// The constant force as a plug-in: the moment of its stance forces in the log
// (constant_force_m{x,y,z}_B) and its mean over the steady window in the summary.
#pragma once

#include <array>
#include <memory>

#include "common/stats.h"
#include "common/stats_json.h"
#include "compensators/constant_force/constant_force.h"
#include "compensators/plugin.h"

namespace mmc::compensators {

class ConstantForcePlugin final : public PluginWithState<ConstantForcePlugin> {
 public:
  using Params = ConstantForceParams;
  static constexpr const char* kSection = "constant_force";
  static constexpr const char* kSwitch = "constant_force.enabled";
  static bool Enabled(const Params& p) { return p.enabled; }
  static std::uint32_t UsesOf(const Params&) { return control::kUsesNothingElse; }

  ConstantForcePlugin(const Params& p, const RunSetup&)
      : owned_(std::make_unique<ConstantForce>(p)), cf_(owned_.get()) {}

  const char* name() const override { return kSection; }
  std::unique_ptr<control::Compensator> TakeCompensator() override { return std::move(owned_); }
  std::vector<Column> Columns() const override {
    std::vector<Column> c;
    for (int k = 0; k < 3; ++k) {
      c.push_back({std::string("constant_force_m") + "xyz"[k] + "_B", "N m",
                   [this, k](const RobotState&) { return cf_->moment_B()[k]; }});
    }
    return c;
  }
  void Observe(const StepView& v) override {
    if (!v.steady) return;
    for (int k = 0; k < 3; ++k) moment_[k].Add(cf_->moment_B()[k]);
  }
  void Summarize(nlohmann::json* j) const override {
    (*j)[kSection] = {{"steady_mean_moment_B_nm",
                       {JsonNumber(moment_[0].mean()), JsonNumber(moment_[1].mean()), JsonNumber(moment_[2].mean())}}};
  }
  template <class A>
  void State(A& ar) {
    ar(moment_);
  }

 private:
  std::unique_ptr<ConstantForce> owned_;
  const ConstantForce* cf_;
  std::array<RunningStat, 3> moment_;
};

}  // namespace mmc::compensators
