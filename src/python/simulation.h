// The scenario, the run and the simulation to step, for Python: a run releases the GIL
// and looks for Ctrl-C between chunks of steps, and stops as the CLI's signal handler
// stops it; a Simulation's calls from several Python threads take turns.
#pragma once

#include <pybind11/pybind11.h>

namespace mmc::python {

// Scenario, load_scenario, parse_scenario, default_scenario, run, info, read_log and
// Simulation, into module m.
void BindSimulation(pybind11::module_& m);

}  // namespace mmc::python
