#include "python/motor_map_bindings.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "motormap/motor_map.h"
#include "python/convert.h"

namespace mmc::python {
namespace {

motormap::Mode ModeFrom(const std::string& name) {
  if (name == "learn") return motormap::Mode::kLearn;
  if (name == "deploy") return motormap::Mode::kDeploy;
  if (name == "never_ending") return motormap::Mode::kNeverEnding;
  throw ConfigError("MotorMap.mode: '" + name + "'; allowed: learn, deploy, never_ending");
}

const char* ModeName(motormap::Mode m) {
  return m == motormap::Mode::kLearn ? "learn" : m == motormap::Mode::kDeploy ? "deploy" : "never_ending";
}

}  // namespace

void BindMotorMap(py::module_& m) {
  using motormap::MotorMap;
  py::class_<MotorMap>(m, "MotorMap")
      .def(py::init([](py::kwargs fields) {
        auto p = ParamsFrom<motormap::MotorMapParams>(fields, "MotorMap");
        motormap::ValidateParams(p, "MotorMap");
        return MotorMap(p);
      }))
      .def_static(
          "load",
          [](const std::string& path) {
            try {
              return MotorMap::Load(path);
            } catch (const std::runtime_error& e) {  // a file that is no map is bad input
              throw ConfigError(e.what());
            }
          },
          py::arg("path"))
      .def("save", &MotorMap::Save, py::arg("path"))
      .def("lookup",
           [](const MotorMap& map, const py::object& x) {
             const Eigen::VectorXd input = RealVector(x, map.params().n_in, "MotorMap.lookup: input");
             Eigen::VectorXd out(map.params().n_out);
             map.Lookup(input, out);
             return out;
           },
           py::arg("input"))
      .def("learn",
           [](MotorMap& map, const py::object& x, double reward, double phase) {
             const Eigen::VectorXd input = RealVector(x, map.params().n_in, "MotorMap.learn: input");
             if (!std::isfinite(reward)) throw py::value_error("learn: reward is NaN or infinite");
             if (!(phase >= 0.0 && phase < 1.0)) {
               throw py::value_error("learn: phase is " + std::string(py::repr(py::float_(phase))) +
                                     ", allowed range [0, 1)");
             }
             Eigen::VectorXd out(map.params().n_out);
             map.Learn(input, reward, out, phase);
             return out;
           },
           py::arg("input"), py::arg("reward"), py::arg("phase") = 0.0)
      .def("winner",
           [](const MotorMap& map, const py::object& x) {
             const Eigen::VectorXd input = RealVector(x, map.params().n_in, "MotorMap.winner: input");
             return map.Winner(input);
           },
           py::arg("input"))
      .def("clear_pending", &MotorMap::ClearPending)
      .def_property("mode", [](const MotorMap& map) { return ModeName(map.mode()); },
                    [](MotorMap& map, const std::string& name) { map.set_mode(ModeFrom(name)); })
      .def_property_readonly("n_in", [](const MotorMap& map) { return map.params().n_in; })
      .def_property_readonly("n_out", [](const MotorMap& map) { return map.params().n_out; })
      .def_property_readonly("shape", [](const MotorMap& map) { return py::make_tuple(map.params().rows, map.params().cols); })
      .def_property_readonly("input_weights", &MotorMap::input_weights, py::return_value_policy::reference_internal)
      .def_property_readonly("output_weights", &MotorMap::output_weights, py::return_value_policy::reference_internal)
      .def_property_readonly("baselines", &MotorMap::baselines, py::return_value_policy::reference_internal)
      .def_property_readonly("gains", &MotorMap::gains, py::return_value_policy::reference_internal)
      .def_property_readonly("phase_means", &MotorMap::phase_means, py::return_value_policy::reference_internal)
      .def_property_readonly("iteration", &MotorMap::iteration)
      .def_property_readonly("epoch", &MotorMap::epoch)
      .def_property_readonly("updates", &MotorMap::updates)
      .def_property_readonly("eta_in_now", &MotorMap::eta_in_now)
      .def_property_readonly("eta_out_now", &MotorMap::eta_out_now)
      .def_property_readonly("radius_now", &MotorMap::radius_now);

  m.def("paper_reward", &motormap::PaperReward, py::arg("e_deg"), py::arg("edot_deg_s"), py::arg("beta") = 0.001);
}

}  // namespace mmc::python
