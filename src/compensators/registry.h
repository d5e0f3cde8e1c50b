// Every compensator the stack can run: one entry each (its plug-in's header and its place
// in the list), each switched on by its own scenario section. A new method is a new folder
// beside these, holding its control::Compensator and its Plugin (plugin.h), and one entry here.
#pragma once

#include "compensators/attitude_pi/attitude_pi_plugin.h"
#include "compensators/constant_force/constant_force_plugin.h"
#include "compensators/l1_adaptive/l1_adaptive_plugin.h"
#include "compensators/mit_integral/mit_integral_plugin.h"
#include "compensators/motor_map/motor_map_plugin.h"
#include "compensators/plugin_registry.h"

namespace mmc::compensators {

using Registry = PluginRegistry<MotorMapPlugin,
                                MitIntegralPlugin,
                                AttitudePiPlugin,
                                L1AdaptivePlugin,
                                ConstantForcePlugin>;
using CompensatorParams = Registry::Params;

}  // namespace mmc::compensators
