// A list of backend entries (backend.h), and what the rest of the system asks of the list
// by a backend's name: its section of the scenario, its checks, its capabilities and its
// controller.
#pragma once

#include <memory>
#include <string>
#include <type_traits>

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
    ParamChecker checker(source);
    checker(field.c_str(), name, Names());
  }

  static Capabilities CapabilitiesOf(const std::string& name) {
    Capabilities c;
    Dispatch(name, [&]<class E>(std::type_identity<E>) { c = E::kCapabilities; });
    return c;
  }

  static double WalkingFromS(const std::string& name, const Params& p) {
    double t = 0.0;
    Dispatch(name, [&]<class E>(std::type_identity<E>) { t = E::WalkingFromS(p.template get<typename E::Params>()); });
    return t;
  }

  static void Check(const std::string& name, Params& p, const CheckSetup& setup) {
    Dispatch(name, [&]<class E>(std::type_identity<E>) { E::Check(p.template get<typename E::Params>(), setup); });
  }

  static std::unique_ptr<control::Controller> Make(const std::string& name, const Params& p,
                                                   const BuildSetup& setup, control::CompensatorStack stack) {
    std::unique_ptr<control::Controller> out;
    Dispatch(name, [&]<class E>(std::type_identity<E>) {
      out = E::Make(p.template get<typename E::Params>(), setup, std::move(stack));
    });
    return out;
  }

 private:
  // Calls f(std::type_identity<E>{}) for the entry E named `name`; false for none.
  template <class F>
  static bool Dispatch(const std::string& name, F&& f) {
    return ((name == B::kName ? (f(std::type_identity<B>{}), true) : false) || ...);
  }
};

}  // namespace mmc::backends
