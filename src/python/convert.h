// Values between Python and the C++ side: JSON and YAML (the strict loader's input and a
// saved Params struct's output) as Python values, tables as NumPy arrays, and a Python
// vector as an Eigen one. Bad input is a TypeError or a ConfigError naming the field.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/config.h"

namespace mmc::python {

namespace py = pybind11;

py::object FromJson(const nlohmann::json& j);

// A Python value as YAML for the strict loader: numbers (NumPy's scalars too), booleans,
// strings (quoted: never read as numbers), lists, tuples, NumPy arrays and dicts. Anything
// else is a TypeError naming the field.
YAML::Node ToYaml(py::handle o, const std::string& source, const std::string& field);

// A saved Params struct's YAML as Python values: maps, lists, numbers, booleans, strings.
py::object FromYaml(const YAML::Node& node);

// A Params struct from keyword fields, loaded strictly as a YAML map would be.
template <class P>
P ParamsFrom(const py::dict& fields, const std::string& source) {
  return LoadParams<P>(ToYaml(fields, source, ""), source);
}

// Columns of a row-major table as a dict of 1-D arrays, in the columns' order.
py::dict Columns(const std::vector<std::string>& names, const std::vector<double>& values);

// An array of `shape` holding a copy of data (row-major).
py::array_t<double> Array(const double* data, std::vector<py::ssize_t> shape);

// `x` as a vector of n finite real numbers: a list, a tuple or a 1-D NumPy array of them.
// Anything else (another shape, complex numbers, strings) is a ConfigError naming `what`.
Eigen::VectorXd RealVector(const py::handle& x, int n, const std::string& what);

}  // namespace mmc::python
