// A list of backend entries (backend.h), and what the rest of the system asks of the list
// by a backend's name: its section of the scenario, its checks, its capabilities and its
// controller.
#pragma once

#include <memory>
#include <string>

#include "backends/backend.h"
#include "common/sections.h"

namespace mmc::backends {

template <class... B>
class BackendRegistry : public NamedEntries<B...> {
  using NamedEntries<B...>::Dispatch;

 public:
  // Every entry's section of the scenario, at its top level.
  using Params = SectionList<B...>;

  static double WalkingFromS(const std::string& name, const Params& p) {
    double t = 0.0;
    Dispatch(name, [&]<class E>(std::type_identity<E>) { t = E::WalkingFromS(p.template get<typename E::Params>()); });
    return t;
  }

  static std::unique_ptr<control::Controller> Make(const std::string& name, const Params& p,
                                                   const BuildSetup& setup, control::CompensatorStack stack) {
    std::unique_ptr<control::Controller> out;
    Dispatch(name, [&]<class E>(std::type_identity<E>) {
      out = E::Make(p.template get<typename E::Params>(), setup, std::move(stack));
    });
    return out;
  }
};

}  // namespace mmc::backends
