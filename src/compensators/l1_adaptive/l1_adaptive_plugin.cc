#include "compensators/l1_adaptive/l1_adaptive_plugin.h"

#include <cmath>

namespace mmc::compensators {
namespace {

constexpr const char* kRows[] = {"dw_x", "dw_y", "dw_z", "dv_x", "dv_y", "dv_z"};

}  // namespace

L1AdaptivePlugin::L1AdaptivePlugin(const Params& p, const RunSetup&)
    : owned_(std::make_unique<L1Adaptive>(p)), l1_(owned_.get()) {}

std::vector<Column> L1AdaptivePlugin::Columns() const {
  std::vector<Column> c;
  for (int k = 0; k < 6; ++k) {
    c.push_back({std::string("l1_") + kRows[k] + "_W", k < 3 ? "rad/s^2" : "m/s^2",
                 [this, k](const RobotState&) { return l1_->estimate()[k]; }});
  }
  return c;
}

void L1AdaptivePlugin::Observe(const StepView& v) {
  if (!v.steady) return;
  for (int k = 0; k < 6; ++k) mean_[k].Add(l1_->estimate()[k]);
}

void L1AdaptivePlugin::Summarize(nlohmann::json* j) const {
  nlohmann::json s = nlohmann::json::object();
  for (int k = 0; k < 6; ++k) {
    const double m = mean_[k].mean();
    s[std::string("steady_mean_") + kRows[k] + "_W"] = std::isfinite(m) ? nlohmann::json(m) : nlohmann::json();
  }
  (*j)[kSection] = s;
}

}  // namespace mmc::compensators
