#include "python/convert.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>

namespace mmc::python {

py::object FromJson(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

YAML::Node ToYaml(py::handle o, const std::string& source, const std::string& field) {
  const py::module_ numpy = py::module_::import("numpy");
  if (py::isinstance(o, numpy.attr("ndarray")) || py::isinstance(o, numpy.attr("generic"))) {
    return ToYaml(o.attr("tolist")(), source, field);  // plain Python values
  }
  if (o.is_none()) return YAML::Node();
  if (py::isinstance<py::bool_>(o)) return YAML::Node(o.cast<bool>());
  if (py::isinstance<py::int_>(o)) {
    try {
      return YAML::Node(o.cast<long long>());
    } catch (const py::cast_error&) {
      // beyond 64 bits: as a number, which the strict loader refuses with the field's range
      return YAML::Node(o.cast<double>());
    }
  }
  if (py::isinstance<py::float_>(o)) return YAML::Node(o.cast<double>());
  if (py::isinstance<py::str>(o)) {
    YAML::Node n(o.cast<std::string>());
    n.SetTag("!");  // a string, as if quoted in a file
    return n;
  }
  if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    std::size_t i = 0;
    for (py::handle e : o) seq.push_back(ToYaml(e, source, field + "[" + std::to_string(i++) + "]"));
    return seq;
  }
  if (py::isinstance<py::dict>(o)) {
    YAML::Node map(YAML::NodeType::Map);
    for (auto kv : o.cast<py::dict>()) {
      const std::string key = py::str(kv.first);
      map[key] = ToYaml(kv.second, source, field.empty() ? key : field + "." + key);
    }
    return map;
  }
  throw py::type_error(source + ": field '" + field + "' is a " + std::string(py::str(o.get_type().attr("__name__"))) +
                       "; allowed: numbers, booleans, strings, lists and dicts of them");
}

py::object FromYaml(const YAML::Node& node) {
  if (node.IsMap()) {
    py::dict d;
    for (const auto& kv : node) d[py::str(kv.first.as<std::string>())] = FromYaml(kv.second);
    return d;
  }
  if (node.IsSequence()) {
    py::list l;
    for (const auto& e : node) l.append(FromYaml(e));
    return l;
  }
  const std::string text = node.as<std::string>();
  if (text == "true" || text == "false") return py::bool_(text == "true");
  double x = 0.0;
  if (YAML::convert<double>::decode(node, x)) return py::float_(x);
  return py::str(text);
}

py::dict Columns(const std::vector<std::string>& names, const std::vector<double>& values) {
  const std::size_t n = names.size(), rows = n ? values.size() / n : 0;
  py::dict out;
  for (std::size_t k = 0; k < n; ++k) {
    py::array_t<double> column(static_cast<py::ssize_t>(rows));
    auto c = column.mutable_unchecked<1>();
    for (std::size_t i = 0; i < rows; ++i) c(static_cast<py::ssize_t>(i)) = values[i * n + k];
    out[py::str(names[k])] = column;
  }
  return out;
}

py::array_t<double> Array(const double* data, std::vector<py::ssize_t> shape) {
  py::array_t<double> a(shape);
  std::copy(data, data + a.size(), a.mutable_data());
  return a;
}

Eigen::VectorXd RealVector(const py::handle& x, int n, const std::string& what) {
  const std::string want = "; allowed: " + std::to_string(n) + " real numbers (a list or a 1-D array)";
  const py::module_ numpy = py::module_::import("numpy");
  py::object a;
  try {
    a = numpy.attr("asarray")(x);
  } catch (const py::error_already_set&) {
    throw ConfigError(what + ": not an array of numbers" + want);
  }
  const std::string kind = py::str(a.attr("dtype").attr("kind"));
  if (kind != "f" && kind != "i" && kind != "u") {
    throw ConfigError(what + ": numbers of dtype " + std::string(py::str(a.attr("dtype"))) + want);
  }
  const auto shape = a.attr("shape").cast<std::vector<py::ssize_t>>();
  if (shape.size() != 1 || shape[0] != n) {
    throw ConfigError(what + ": an array of shape " + std::string(py::str(a.attr("shape"))) + want);
  }
  const Eigen::VectorXd v = a.attr("astype")("float64").cast<Eigen::VectorXd>();
  if (!v.allFinite()) throw ConfigError(what + ": a value is NaN or infinite" + want);
  return v;
}

}  // namespace mmc::python
