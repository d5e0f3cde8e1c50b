// Every compensator the stack can run, each switched on by its own scenario section.
// A new method is a new file, a section here and one entry in the table in registry.cc.
#pragma once

#include <memory>
#include <vector>

#include "control/compensators/attitude_pi.h"
#include "control/compensators/l1_adaptive.h"
#include "control/compensators/mit_integral.h"
#include "control/controller.h"
#include "control/mmc/attitude_motor_map.h"

namespace mmc::control {

struct CompensatorParams {
  AttitudeMotorMapParams motor_map;   // on unless motor_map.mode is off
  MitIntegralParams mit_integral;  // on with mit_integral.enabled
  AttitudePiParams attitude_pi;    // on with attitude_pi.enabled
  L1AdaptiveParams l1_adaptive;    // on with l1_adaptive.enabled

  template <class V>
  void Visit(V& v) {
    v.Section("motor_map", motor_map);
    v.Section("mit_integral", mit_integral);
    v.Section("attitude_pi", attitude_pi);
    v.Section("l1_adaptive", l1_adaptive);
  }
};

// The compensators that `p` switches on, in the table's order.
std::vector<std::unique_ptr<Compensator>> MakeCompensators(const CompensatorParams& p);

}  // namespace mmc::control
