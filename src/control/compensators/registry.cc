#include "control/compensators/registry.h"

namespace mmc::control {
namespace {

struct Entry {
  bool (*on)(const CompensatorParams&);
  std::unique_ptr<Compensator> (*make)(const CompensatorParams&);
};

constexpr Entry kRegistry[] = {
    {[](const CompensatorParams& p) { return p.motor_map.mode != "off"; },
     [](const CompensatorParams& p) -> std::unique_ptr<Compensator> {
       return std::make_unique<AttitudeMotorMap>(p.motor_map);
     }},
    {[](const CompensatorParams& p) { return p.mit_integral.enabled; },
     [](const CompensatorParams& p) -> std::unique_ptr<Compensator> {
       return std::make_unique<MitIntegral>(p.mit_integral);
     }},
    {[](const CompensatorParams& p) { return p.attitude_pi.enabled; },
     [](const CompensatorParams& p) -> std::unique_ptr<Compensator> {
       return std::make_unique<AttitudePi>(p.attitude_pi);
     }},
    {[](const CompensatorParams& p) { return p.l1_adaptive.enabled; },
     [](const CompensatorParams& p) -> std::unique_ptr<Compensator> {
       return std::make_unique<L1Adaptive>(p.l1_adaptive);
     }},
};

}  // namespace

std::vector<std::unique_ptr<Compensator>> MakeCompensators(const CompensatorParams& p) {
  std::vector<std::unique_ptr<Compensator>> out;
  for (const Entry& e : kRegistry) {
    if (e.on(p)) out.push_back(e.make(p));
  }
  return out;
}

}  // namespace mmc::control
