// MIT's speed-gated integral as a plug-in: its reference offsets in the log and the summary.
#pragma once

#include "compensators/mit_integral/mit_integral.h"
#include "compensators/reference_offset_plugin.h"

namespace mmc::compensators {

class MitIntegralPlugin final : public ReferenceOffsetPlugin<MitIntegral, MitIntegralPlugin> {
 public:
  using Params = MitIntegralParams;
  static constexpr const char* kSection = "mit_integral";
  static constexpr const char* kSwitch = "mit_integral.enabled";
  static bool Enabled(const Params& p) { return p.enabled; }
  static std::uint32_t UsesOf(const Params&) { return control::kWritesReferenceOffset; }

  MitIntegralPlugin(const Params& p, const RunSetup&) : ReferenceOffsetPlugin(p) {}
};

}  // namespace mmc::compensators
