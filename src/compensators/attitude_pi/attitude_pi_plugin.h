// The attitude PI as a plug-in: its reference offsets in the log and the summary.
#pragma once

#include "compensators/attitude_pi/attitude_pi.h"
#include "compensators/reference_offset_plugin.h"

namespace mmc::compensators {

class AttitudePiPlugin final : public ReferenceOffsetPlugin<AttitudePi, AttitudePiPlugin> {
 public:
  using Params = AttitudePiParams;
  static constexpr const char* kSection = "attitude_pi";
  static constexpr const char* kSwitch = "attitude_pi.enabled";
  static bool Enabled(const Params& p) { return p.enabled; }
  static std::uint32_t UsesOf(const Params&) { return control::kWritesReferenceOffset; }

  AttitudePiPlugin(const Params& p, const RunSetup&) : ReferenceOffsetPlugin(p) {}
};

}  // namespace mmc::compensators
