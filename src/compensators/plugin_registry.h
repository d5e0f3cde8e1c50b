// A list of compensator plug-ins, and what the rest of the system needs of the list: their
// scenario sections, the enabled ones for a run, and what each needs of its controller.
//
// A plug-in class P provides
//   using Params = ...;                       its scenario section's struct (Visit, defaults)
//   static constexpr const char* kSection;    the section's key ("attitude_pi")
//   static constexpr const char* kSwitch;     the field that turns it on ("attitude_pi.enabled")
//   static bool Enabled(const Params&);
//   static std::uint32_t UsesOf(const Params&);   control::Uses flags beyond per-leg forces
//   P(const Params&, const RunSetup&);        built for a run in which it is enabled
// and optionally
//   static void ResolvePaths(Params&, const std::filesystem::path& dir);  (files beside the scenario)
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/sections.h"
#include "compensators/plugin.h"

namespace mmc::compensators {

// An enabled compensator, as a controller's check sees it.
struct EnabledCompensator {
  const char* section;
  const char* switch_field;
  std::uint32_t uses;
};

template <class... P>
class PluginRegistry {
 public:
  // Every plug-in's section of the scenario, at its top level.
  using Params = SectionList<P...>;

  // Paths in the sections are taken relative to `dir`.
  static void ResolvePaths(Params& p, const std::filesystem::path& dir) {
    (ResolveOne<P>(p.template get<typename P::Params>(), dir), ...);
  }

  // Every plug-in's section key, in the list's order.
  static std::vector<std::string> Sections() { return {P::kSection...}; }

  static std::vector<EnabledCompensator> Enabled(const Params& p) {
    std::vector<EnabledCompensator> out;
    (AddIfEnabled<P>(p.template get<typename P::Params>(), &out), ...);
    return out;
  }

  // The plug-ins of the enabled compensators, in the list's order.
  static std::vector<std::unique_ptr<Plugin>> Make(const Params& p, const RunSetup& setup) {
    std::vector<std::unique_ptr<Plugin>> out;
    (MakeIfEnabled<P>(p.template get<typename P::Params>(), setup, &out), ...);
    return out;
  }

 private:
  template <class Q>
  static void ResolveOne(typename Q::Params& p, const std::filesystem::path& dir) {
    if constexpr (requires { Q::ResolvePaths(p, dir); }) Q::ResolvePaths(p, dir);
  }
  template <class Q>
  static void AddIfEnabled(const typename Q::Params& p, std::vector<EnabledCompensator>* out) {
    if (Q::Enabled(p)) out->push_back({Q::kSection, Q::kSwitch, Q::UsesOf(p)});
  }
  template <class Q>
  static void MakeIfEnabled(const typename Q::Params& p, const RunSetup& setup,
                            std::vector<std::unique_ptr<Plugin>>* out) {
    if (Q::Enabled(p)) out->push_back(std::make_unique<Q>(p, setup));
  }
};

}  // namespace mmc::compensators
