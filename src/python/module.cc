// The Python module cheetah_mmc: the scenario loader, a simulation to step or run, a
// run's log as NumPy arrays, the robot report, and the motor map library on its own.
// Errors are the CLI's: a ConfigError (a ValueError) with the same text. The signatures and
// docs are in cheetah_mmc.pyi; each job is a file of its own here.
#include <pybind11/pybind11.h>

#include "common/config.h"
#include "common/resources.h"
#include "python/motor_map_bindings.h"
#include "python/simulation.h"

namespace py = pybind11;

PYBIND11_MODULE(cheetah_mmc, m) {
  m.doc() = "Mini Cheetah attitude control with MPC, WBIC and a motor map; see cheetah_mmc.pyi";
  py::register_exception<mmc::ConfigError>(m, "ConfigError", PyExc_ValueError);
  mmc::python::BindSimulation(m);
  mmc::python::BindMotorMap(m);
  m.def("data_dir", &mmc::DataDir);
}
