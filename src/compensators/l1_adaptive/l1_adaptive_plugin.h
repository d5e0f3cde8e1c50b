// L1-adaptive control as a plug-in: its disturbance estimate in the log (l1_dw_x_W ...,
// l1_dv_z_W) and its mean over the steady window in the summary.
#pragma once

#include <array>
#include <memory>

#include "common/stats.h"
#include "compensators/l1_adaptive/l1_adaptive.h"
#include "compensators/plugin.h"

namespace mmc::compensators {

class L1AdaptivePlugin final : public PluginWithState<L1AdaptivePlugin> {
 public:
  using Params = L1AdaptiveParams;
  static constexpr const char* kSection = "l1_adaptive";
  static constexpr const char* kSwitch = "l1_adaptive.enabled";
  static bool Enabled(const Params& p) { return p.enabled; }
  static std::uint32_t UsesOf(const Params&) {
    return control::kWritesPlannerModel | control::kReadsBodyModel | control::kReadsCommandedForces;
  }

  L1AdaptivePlugin(const Params& p, const RunSetup&);

  const char* name() const override { return kSection; }
  std::unique_ptr<control::Compensator> TakeCompensator() override { return std::move(owned_); }
  std::vector<Column> Columns() const override;
  void Observe(const StepView& v) override;
  void Summarize(nlohmann::json* j) const override;

  template <class A>
  void State(A& ar) {
    ar(mean_);
  }

 private:
  std::unique_ptr<L1Adaptive> owned_;
  const L1Adaptive* l1_;
  std::array<RunningStat, 6> mean_;  // of the estimate, over the steady window
};

}  // namespace mmc::compensators
