// A list of plant entries (plant_entry.h), and what the rest of the system asks of the list
// by an engine's name: its section of the scenario, its checks, its capabilities and the
// engine.
#pragma once

#include <memory>
#include <string>

#include "common/sections.h"
#include "plants/plant_entry.h"

namespace mmc::plants {

template <class... P>
class PlantRegistry : public NamedEntries<P...> {
  using NamedEntries<P...>::Dispatch;

 public:
  // Every entry's section of the scenario, at its top level.
  using Params = SectionList<P...>;

  static std::unique_ptr<sim::Engine> Make(const std::string& name, const Params& p, const BuildSetup& setup) {
    std::unique_ptr<sim::Engine> out;
    Dispatch(name, [&]<class E>(std::type_identity<E>) { out = E::Make(p.template get<typename E::Params>(), setup); });
    return out;
  }
};

}  // namespace mmc::plants
