// The motor map library on its own, for Python: cheetah_mmc.MotorMap, its weights as live
// NumPy views.
#pragma once

#include <pybind11/pybind11.h>

namespace mmc::python {

// MotorMap and paper_reward, into module m.
void BindMotorMap(pybind11::module_& m);

}  // namespace mmc::python
