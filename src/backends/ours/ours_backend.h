// The `ours` backend: this project's convex MPC + WBIC (control/locomotion), stepped at the
// physics rate with the compensators beside it, on any robot description. Its parameters
// are the scenario's `locomotion` section; it has no section of its own.
#pragma once

#include <memory>

#include "backends/backend.h"
#include "control/compensation/compensator_stack.h"

namespace mmc::backends {

struct OursBackend {
  struct Params {
    template <class V>
    void Visit(V&) {}
  };
  static constexpr const char* kName = "ours";
  static constexpr const char* kSection = nullptr;
  static constexpr Capabilities kCapabilities{};

  static double WalkingFromS(const Params&) { return 0.0; }
  static void Check(Params&, const CheckSetup&) {}
  // With controller_knows_load (the oracle), the controller's model carries the load, and
  // the MPC its mass, its COM and the inertia it adds about the COM in the stand pose.
  static std::unique_ptr<control::Controller> Make(const Params&, const BuildSetup& setup,
                                                   control::CompensatorStack stack);
};

}  // namespace mmc::backends
