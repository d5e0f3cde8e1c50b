// A list of backend entries (backend.h), and what the rest of the system asks of the list
// by a backend's name: its section of the scenario, its checks, its capabilities and its
// controller.
#pragma once

#include <memory>
#include <string>

#include "backends/backend.h"
#include "common/config.h"
#include "common/sections.h"

namespace mmc::backends {

template <class... B>
class BackendRegistry {
 public:
  // Every entry's section of the scenario, at its top level.
  using Params = SectionList<B...>;

  // The names, in the list's order.
  static Choices Names() { return {B::kName...}; }

  // Throws ConfigError naming `field` and the allowed names unless `name` is an entry's.
  static void CheckName(const std::string& name, const std::string& source, const std::string& field) {
    if (((name == B::kName) || ...)) return;
    std::string allowed;
    for (const std::string& n : Names()) allowed += (allowed.empty() ? "" : ", ") + n;
    throw ConfigError(source + ": field '" + field + "' is '" + name + "', allowed values: " + allowed);
  }

  static Capabilities CapabilitiesOf(const std::string& name) {
    Capabilities c;
    ((name == B::kName ? (c = B::kCapabilities, true) : false) || ...);
    return c;
  }

  static double WalkingFromS(const std::string& name, const Params& p) {
    double t = 0.0;
    ((name == B::kName ? (t = B::WalkingFromS(p.template get<typename B::Params>()), true) : false) || ...);
    return t;
  }

  static void Check(const std::string& name, Params& p, const CheckSetup& setup) {
    ((name == B::kName ? (B::Check(p.template get<typename B::Params>(), setup), true) : false) || ...);
  }

  static std::unique_ptr<control::Controller> Make(const std::string& name, const Params& p,
                                                   const BuildSetup& setup, control::CompensatorStack stack) {
    std::unique_ptr<control::Controller> out;
    ((name == B::kName ? (out = B::Make(p.template get<typename B::Params>(), setup, std::move(stack)), true)
                       : false) ||
     ...);
    return out;
  }
};

}  // namespace mmc::backends
