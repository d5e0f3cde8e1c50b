// Strict parameter loading.
//
// Every parameter struct lists its fields once, in a member template
//
//   template <class V> void Visit(V& v) {
//     v("kp", kp, {0.0, 1e4}, kNewtonPerMeter);  // a number: its allowed closed range, its unit
//     v("name", name);                   // a string
//     v("gait", gait, kGaitNames);       // an enum, by the names of its values
//     v.Section("swing", swing);         // a nested struct
//   }
//
// and the visitors walk that list: YamlReader loads it strictly (an unknown key, a
// wrong type, NaN or a value out of range is a ConfigError naming the file, the full
// key path and the allowed range), YamlWriter saves it (the resolved scenario),
// CheckParams validates a struct built in code, and the robot scaling multiplies each
// number by its unit's factor (common/units.h). A number without a unit does not compile.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/units.h"

namespace mmc {

// A bad configuration: the message names the source, the field and the allowed range.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A closed range [lo, hi] for a number.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
};

// Allowed values of a string field.
using Choices = std::vector<std::string>;
// Names of a fixed-size list's entries, quoted in errors beside the index.
using Labels = std::vector<std::string>;

// The YAML spelling of each value of an enum field, e.g.
//   inline constexpr Names<Gait, 2> kGaitNames = {{{Gait::kStand, "stand"}, {Gait::kTrot, "trot"}}};
// Files hold the names; the code switches on the enum, which the compiler checks.
template <class E>
struct Named {
  E value;
  const char* name;
};
template <class E, std::size_t N>
using Names = std::array<Named<E>, N>;

// The name of x ("?" for a value not in the table).
template <class E, std::size_t N>
constexpr const char* NameOf(E x, const Names<E, N>& names) {
  for (const auto& n : names) {
    if (n.value == x) return n.name;
  }
  return "?";
}
// The names, as the allowed values of a string field.
template <class E, std::size_t N>
Choices ChoicesOf(const Names<E, N>& names) {
  Choices c;
  for (const auto& n : names) c.push_back(n.name);
  return c;
}
// The value named `name`; a ConfigError naming `field` and the allowed names otherwise.
template <class E, std::size_t N>
E ValueOf(const std::string& name, const Names<E, N>& names, const std::string& field) {
  for (const auto& n : names) {
    if (name == n.name) return n.value;
  }
  std::string allowed;
  for (const auto& n : names) {
    if (!allowed.empty()) allowed += ", ";
    allowed += n.name;
  }
  throw ConfigError(field + " is '" + name + "', allowed values: " + allowed);
}

std::string FormatRange(const Range& r);
// A number as errors quote it (six significant digits).
std::string FormatNumber(double x);

// "field[i]", or "field[i] (label)" when the entry has a label.
std::string Entry(const std::string& field, std::size_t i, const Labels& labels);

// Throws ConfigError unless x is finite and in r.
void CheckValue(const std::string& source, const std::string& field, double x, const Range& r);

// Loads a struct from a YAML map, rejecting unknown keys. Missing keys keep the
// struct's in-class defaults, which the resolved scenario then records.
class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string source, std::string prefix = "");

  void operator()(const char* key, double& x, Range r, const Unit&);
  void operator()(const char* key, int& x, Range r, const Unit&);
  void operator()(const char* key, std::uint64_t& x);
  void operator()(const char* key, bool& x);
  void operator()(const char* key, std::string& x, const Choices& choices = {});
  template <class E, std::size_t N>
  void operator()(const char* key, E& x, const Names<E, N>& names) {
    std::string name = NameOf(x, names);
    (*this)(key, name, ChoicesOf(names));
    x = ValueOf(name, names, Path(key));
  }
  void operator()(const char* key, std::vector<double>& x, Range r, const Unit&);
  // A list of names: each non-empty, none twice.
  void operator()(const char* key, std::vector<std::string>& x);
  // A fixed-size list: one unit for all its entries, or one per entry.
  template <std::size_t N, class U>
    requires UnitOrUnits<U>
  void operator()(const char* key, std::array<double, N>& x, Range r, const U&, const Labels& labels = {}) {
    std::vector<double> v(x.begin(), x.end());
    if (!Take(key)) return;
    ReadVector(key, v, r, N, labels);
    std::copy(v.begin(), v.end(), x.begin());
  }

  template <class S>
  void Section(const char* key, S& s, const SectionUnits& = {}) {
    if (!Take(key)) return;
    YAML::Node child = node_[key];
    if (!child.IsMap() && !child.IsNull()) {
      throw ConfigError(source_ + ": field '" + Path(key) + "' must be a map");
    }
    YamlReader sub(child, source_, Path(key) + ".");
    s.Visit(sub);
    sub.Finish();
  }
  // A list of sections, each a map of S's fields ("key[i].field" in errors).
  template <class S>
  void List(const char* key, std::vector<S>& list) {
    if (!Take(key)) return;
    const YAML::Node seq = node_[key];
    if (!seq.IsSequence()) throw ConfigError(source_ + ": field '" + Path(key) + "' must be a list");
    list.assign(seq.size(), S{});
    for (std::size_t i = 0; i < seq.size(); ++i) {
      YamlReader sub(seq[i], source_, Path(key) + "[" + std::to_string(i) + "].");
      list[i].Visit(sub);
      sub.Finish();
    }
  }

  // Throws on any key of the map that no field took.
  void Finish() const;

 private:
  bool Take(const char* key);
  std::string Path(const char* key) const { return prefix_ + key; }
  void ReadVector(const char* key, std::vector<double>& x, Range r, std::size_t size,
                  const Labels& labels = {});
  // n as a T, or a ConfigError saying that `field` must be `expected`.
  template <class T>
  T ReadScalar(const YAML::Node& n, const std::string& field, const std::string& expected) const;

  YAML::Node node_;
  std::string source_;
  std::string prefix_;
  std::set<std::string> taken_;
};

// Writes every field of a struct into a YAML map.
class YamlWriter {
 public:
  explicit YamlWriter(YAML::Node node) : node_(std::move(node)) {}

  template <class T, class... Rest>
  void operator()(const char* key, const T& x, Rest&&...) {
    node_[key] = x;
  }
  template <class E, std::size_t N>
  void operator()(const char* key, const E& x, const Names<E, N>& names) {
    node_[key] = NameOf(x, names);
  }
  template <std::size_t N, class... Rest>
  void operator()(const char* key, const std::array<double, N>& x, Rest&&...) {
    node_[key] = std::vector<double>(x.begin(), x.end());
    node_[key].SetStyle(YAML::EmitterStyle::Flow);
  }
  template <class T, class... Rest>
  void operator()(const char* key, const std::vector<T>& x, Rest&&...) {
    node_[key] = x;
    node_[key].SetStyle(YAML::EmitterStyle::Flow);
  }
  template <class S>
  void Section(const char* key, S& s, const SectionUnits& = {}) {
    YAML::Node child(YAML::NodeType::Map);
    YamlWriter sub(child);
    s.Visit(sub);
    node_[key] = child;
  }
  template <class S>
  void List(const char* key, std::vector<S>& list) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (S& s : list) {
      YAML::Node child(YAML::NodeType::Map);
      YamlWriter sub(child);
      s.Visit(sub);
      seq.push_back(child);
    }
    node_[key] = seq;
  }

 private:
  YAML::Node node_;
};

// Range-checks a struct built in code, for components to validate their Params.
class ParamChecker {
 public:
  explicit ParamChecker(std::string source, std::string prefix = "")
      : source_(std::move(source)), prefix_(std::move(prefix)) {}

  void operator()(const char* key, const double& x, Range r, const Unit&) {
    CheckValue(source_, prefix_ + key, x, r);
  }
  void operator()(const char* key, const int& x, Range r, const Unit&) {
    CheckValue(source_, prefix_ + key, x, r);
  }
  void operator()(const char*, const std::uint64_t&) {}
  void operator()(const char*, const bool&) {}
  void operator()(const char* key, const std::string& x, const Choices& choices = {});
  template <class E, std::size_t N>
  void operator()(const char* key, const E& x, const Names<E, N>& names) {
    (*this)(key, std::string(NameOf(x, names)), ChoicesOf(names));
  }
  void operator()(const char* key, const std::vector<double>& x, Range r, const Unit&) {
    for (double e : x) CheckValue(source_, prefix_ + key, e, r);
  }
  void operator()(const char* key, const std::vector<std::string>& x);
  template <std::size_t N, class U>
    requires UnitOrUnits<U>
  void operator()(const char* key, const std::array<double, N>& x, Range r, const U&, const Labels& labels = {}) {
    for (std::size_t i = 0; i < N; ++i) CheckValue(source_, Entry(prefix_ + key, i, labels), x[i], r);
  }
  template <class S>
  void Section(const char* key, S& s, const SectionUnits& = {}) {
    ParamChecker sub(source_, prefix_ + key + ".");
    s.Visit(sub);
  }
  template <class S>
  void List(const char* key, std::vector<S>& list) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      ParamChecker sub(source_, prefix_ + key + "[" + std::to_string(i) + "].");
      list[i].Visit(sub);
    }
  }

 private:
  std::string source_;
  std::string prefix_;
};

// Validates a Params struct; `source` names the component in the error.
// Visit is one non-const member template so that a single field list also serves loading;
// the checker and the writer only read through it.
template <class P>
void CheckParams(const P& p, const std::string& source) {
  ParamChecker checker(source);
  const_cast<P&>(p).Visit(checker);
}

template <class P>
P LoadParams(const YAML::Node& node, const std::string& source) {
  P p;
  YamlReader reader(node, source);
  p.Visit(reader);
  reader.Finish();
  return p;
}

template <class P>
YAML::Node SaveParams(const P& p) {
  YAML::Node node(YAML::NodeType::Map);
  YamlWriter writer(node);
  const_cast<P&>(p).Visit(writer);
  return node;
}

// The top-level fields in which two saved parameter sets differ, each as its key and both
// values in YAML's flow style ("front_leg_mass_scale", "1", "2"), in `a`'s order.
struct FieldDifference {
  std::string key, a, b;
};
std::vector<FieldDifference> DiffParams(const YAML::Node& a, const YAML::Node& b);

// Applies "a.b.c=value" overrides to a YAML tree; the value is parsed as YAML.
// Throws ConfigError on a malformed override. Unknown keys are caught later by the
// strict reader, which names them.
void ApplyOverrides(YAML::Node& root, const std::vector<std::string>& overrides);

// A relative, non-empty *path names a file in `dir` (a scenario's folder): made absolute there.
void ResolveBeside(const std::filesystem::path& dir, std::string* path);

// Why the file at `path` cannot be read as a file ("no such file", "is a directory, not a
// file", ...), or "" when it can.
std::string FileProblem(const std::string& path);

// Reads a YAML file; a missing, unreadable or malformed file is a ConfigError naming it.
// An empty file (or one of comments only) is a null node.
YAML::Node LoadYamlFile(const std::string& path);
// Parses YAML text; malformed text is a ConfigError naming `source`. Empty text is a null
// node.
YAML::Node ParseYaml(const std::string& text, const std::string& source);

}  // namespace mmc
