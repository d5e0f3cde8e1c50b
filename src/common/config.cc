#include "common/config.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>

namespace mmc {

std::string FormatRange(const Range& r) {
  std::ostringstream s;
  s << "[" << r.lo << ", " << r.hi << "]";
  return s.str();
}

std::string FormatNumber(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string Entry(const std::string& field, std::size_t i, const Labels& labels) {
  std::string e = field + "[" + std::to_string(i) + "]";
  if (i < labels.size()) e += " (" + labels[i] + ")";
  return e;
}

void CheckValue(const std::string& source, const std::string& field, double x, const Range& r) {
  if (std::isnan(x) || x < r.lo || x > r.hi) {
    std::ostringstream s;
    s << source << ": field '" << field << "' is " << x << ", allowed range " << FormatRange(r);
    throw ConfigError(s.str());
  }
}

YamlReader::YamlReader(YAML::Node node, std::string source, std::string prefix)
    : node_(std::move(node)), source_(std::move(source)), prefix_(std::move(prefix)) {
  if (!node_.IsMap() && !node_.IsNull() && node_.IsDefined()) {
    throw ConfigError(source_ + ": '" + (prefix_.empty() ? "<root>" : prefix_) +
                      "' must be a map of fields");
  }
}

bool YamlReader::Take(const char* key) {
  taken_.insert(key);
  return node_.IsMap() && node_[key].IsDefined();
}

template <class T>
T YamlReader::ReadScalar(const YAML::Node& n, const std::string& field,
                         const std::string& expected) const {
  // a negative number must not wrap around into an unsigned field, and a quoted scalar
  // ("2") is a string, not a number
  const bool sign_ok = !(std::is_unsigned_v<T> && n.IsScalar() && n.Scalar().starts_with("-"));
  const bool quoted = n.IsScalar() && n.Tag() == "!";
  if (n.IsScalar() && sign_ok && !quoted) {
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
    }
  }
  throw ConfigError(source_ + ": field '" + field + "' must be " + expected +
                    (quoted ? ", got the string \"" + n.Scalar() + "\""
                            : n.IsScalar() ? ", got '" + n.Scalar() + "'" : ""));
}

void YamlReader::operator()(const char* key, double& x, Range r, const Unit&) {
  if (!Take(key)) return;
  const double v = ReadScalar<double>(node_[key], Path(key), "a number");
  CheckValue(source_, Path(key), v, r);
  x = v;
}

void YamlReader::operator()(const char* key, int& x, Range r, const Unit&) {
  if (!Take(key)) return;
  const int v = ReadScalar<int>(node_[key], Path(key), "an integer in " + FormatRange(r));
  CheckValue(source_, Path(key), v, r);
  x = v;
}

void YamlReader::operator()(const char* key, std::uint64_t& x) {
  if (!Take(key)) return;
  x = ReadScalar<std::uint64_t>(node_[key], Path(key), "a non-negative integer");
}

void YamlReader::operator()(const char* key, bool& x) {
  if (!Take(key)) return;
  x = ReadScalar<bool>(node_[key], Path(key), "true or false");
}

void YamlReader::operator()(const char* key, std::string& x, const Choices& choices) {
  if (!Take(key)) return;
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) throw ConfigError(source_ + ": field '" + Path(key) + "' must be a string");
  ParamChecker(source_, prefix_)(key, n.Scalar(), choices);
  x = n.Scalar();
}

void YamlReader::operator()(const char* key, std::vector<double>& x, Range r, const Unit&) {
  if (!Take(key)) return;
  ReadVector(key, x, r, 0);
}

void YamlReader::operator()(const char* key, std::vector<std::string>& x) {
  if (!Take(key)) return;
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) throw ConfigError(source_ + ": field '" + Path(key) + "' must be a list of names");
  std::vector<std::string> v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) {
      throw ConfigError(source_ + ": field '" + Path(key) + "[" + std::to_string(i) + "]' must be a name");
    }
    v.push_back(n[i].Scalar());
  }
  ParamChecker(source_, prefix_)(key, v);
  x = std::move(v);
}

void YamlReader::ReadVector(const char* key, std::vector<double>& x, Range r, std::size_t size,
                            const Labels& labels) {
  const YAML::Node n = node_[key];
  const std::string field = Path(key);
  if (!n.IsSequence() || (size > 0 && n.size() != size)) {
    throw ConfigError(source_ + ": field '" + field + "' must be a list of " +
                      (size > 0 ? std::to_string(size) + " " : "") + "numbers in " +
                      FormatRange(r));
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string fi = Entry(field, i, labels);
    v.push_back(ReadScalar<double>(n[i], fi, "a number"));
    CheckValue(source_, fi, v.back(), r);
  }
  x = std::move(v);
}

void YamlReader::Finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    // a complex key (`? {a: 1}: ...`) is no field name
    if (!kv.first.IsScalar()) {
      throw ConfigError(source_ + ": a key under '" + (prefix_.empty() ? "(top)" : prefix_.substr(0, prefix_.size() - 1)) +
                        "' is not a name");
    }
    const std::string k = kv.first.as<std::string>();
    if (!taken_.count(k)) {
      std::string known;
      for (const auto& t : taken_) known += (known.empty() ? "" : ", ") + t;
      throw ConfigError(source_ + ": unknown key '" + prefix_ + k + "' (known keys here: " +
                        known + ")");
    }
  }
}

void ParamChecker::operator()(const char* key, const std::string& x, const Choices& choices) {
  if (choices.empty()) return;
  for (const auto& c : choices) {
    if (c == x) return;
  }
  std::string allowed;
  for (const auto& c : choices) allowed += (allowed.empty() ? "" : ", ") + c;
  throw ConfigError(source_ + ": field '" + prefix_ + key + "' is '" + x +
                    "', allowed values: " + allowed);
}

void ParamChecker::operator()(const char* key, const std::vector<std::string>& x) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::string field = prefix_ + key + "[" + std::to_string(i) + "]";
    if (x[i].empty()) throw ConfigError(source_ + ": field '" + field + "' is empty");
    for (std::size_t j = 0; j < i; ++j) {
      if (x[j] == x[i]) throw ConfigError(source_ + ": field '" + field + "' repeats '" + x[i] + "'");
    }
  }
}

std::vector<FieldDifference> DiffParams(const YAML::Node& a, const YAML::Node& b) {
  const auto text = [](const YAML::Node& n) {
    YAML::Emitter e;
    e << YAML::Flow << n;
    return std::string(e.c_str());
  };
  std::vector<FieldDifference> d;
  for (const auto& field : a) {
    const std::string key = field.first.as<std::string>();
    FieldDifference f{key, text(field.second), text(b[key])};
    if (f.a != f.b) d.push_back(std::move(f));
  }
  return d;
}

void ApplyOverrides(YAML::Node& root, const std::vector<std::string>& overrides) {
  if (!overrides.empty() && (root.IsNull() || !root.IsDefined())) root = YAML::Node(YAML::NodeType::Map);
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ConfigError("--set '" + o + "': expected key.path=value");
    }
    const std::string path = o.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw ConfigError("--set '" + o + "': malformed value: " + e.what());
    }
    std::vector<std::string> keys;
    std::stringstream ss(path);
    for (std::string k; std::getline(ss, k, '.');) {
      if (k.empty()) throw ConfigError("--set '" + o + "': empty key in '" + path + "'");
      keys.push_back(k);
    }
    // yaml-cpp nodes are handles: walk with reset() so that assignment never writes
    // through to the parent's value.
    YAML::Node node;
    node.reset(root);
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
      if (node[keys[i]].IsDefined() && !node[keys[i]].IsMap()) {
        throw ConfigError("--set '" + o + "': '" + keys[i] + "' is not a section");
      }
      YAML::Node child = node[keys[i]];
      node.reset(child);
    }
    node[keys.back()] = value;
  }
}

void ResolveBeside(const std::filesystem::path& dir, std::string* path) {
  if (!path->empty() && std::filesystem::path(*path).is_relative()) {
    *path = (dir / *path).lexically_normal().string();
  }
}

std::string FileProblem(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (path.empty()) return "an empty file name";
  if (!std::filesystem::exists(status)) return "no such file";
  if (std::filesystem::is_directory(status)) return "is a directory, not a file";
  if (!std::filesystem::is_regular_file(status)) return "is not a regular file";
  if (!std::ifstream(path)) return "cannot be read (permission denied)";
  return "";
}

YAML::Node LoadYamlFile(const std::string& path) {
  if (const std::string problem = FileProblem(path); !problem.empty()) {
    throw ConfigError((path.empty() ? "''" : path) + ": " + problem);
  }
  std::ifstream f(path);
  const std::string text((std::istreambuf_iterator<char>(f)), {});
  return ParseYaml(text, path);
}

YAML::Node ParseYaml(const std::string& text, const std::string& source) {
  // yaml-cpp reads text with a NUL byte as text ending there, and says little of why
  // binary data fails: a file that is not text is named as such
  if (text.find('\0') != std::string::npos) {
    throw ConfigError(source + ": not YAML text (it holds a NUL byte: a binary file?)");
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const std::string why = e.what();
    throw ConfigError(source + ": malformed YAML" + (why.empty() ? std::string(" (not text?)") : ": " + why));
  }
}

}  // namespace mmc
