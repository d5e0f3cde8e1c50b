// The robot report: what a scenario's robot is, as its description derived it from the
// compiled model, and what the scenario does to it. The CLI's `info` prints it and
// Python's cheetah_mmc.info() returns it, as the same JSON object:
//   robot, model                  the description's file and its MJCF
//   bodies[]                      each body's nominal mass, kg (plant_mass_kg where the load changes it)
//   leg_link_mass_kg, total_mass_kg  nominal and plant (loaded), kg
//   description                   the derived quantities: the stand pose's COM and inertia in B,
//                                 the MPC's mass and inertia, the force limits, heights (m)
//   legs.<leg>                    per leg in the controller's order: the stand pose, the foot
//                                 (its geom, shape and contact radius, m), the hip in B (m), and per
//                                 joint its axis in B, range (rad), torque limit (N m) and the
//                                 torques that hold the stand pose, nominal and loaded, with
//                                 their share of the limit
//   stand_torque_*                the worst joint's share, nominal and loaded
//   controller                    the controller's numbers as this scenario runs them (scaled)
//   load                          the scenario's load
#pragma once

#include <nlohmann/json.hpp>

#include "experiment/scenario.h"

namespace mmc::experiment {

// Compiles the scenario's robot once, applies its load to a copy; throws ConfigError on a
// bad robot description.
nlohmann::json RobotReport(const Scenario& s);

}  // namespace mmc::experiment
