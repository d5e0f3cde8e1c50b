// Every number of a Params struct, with its unit: a visitor over the struct's field list
// (Visit) that calls
//   f(path, x, unit, entry)      x a double& ("section.key", entry 0 for a scalar), or
//   f(path, n, unit, 0)          n an int& (an integer field)
// once per scalar and per list entry, with a host's roles (SectionUnits) resolved; a unit
// left unresolved by its section is a std::logic_error. Strings, enums, flags and seeds
// carry no quantity and are skipped.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/config.h"

namespace mmc {

template <class F>
class NumberWalker {
 public:
  explicit NumberWalker(F& f, std::string prefix = "", SectionUnits roles = {})
      : f_(f), prefix_(std::move(prefix)), roles_(roles) {}

  void operator()(const char* key, double& x, Range, const Unit& u) { f_(prefix_ + key, x, Resolve(key, u), 0); }
  void operator()(const char* key, int& x, Range, const Unit& u) { f_(prefix_ + key, x, Resolve(key, u), 0); }
  void operator()(const char*, std::uint64_t&) {}
  void operator()(const char*, bool&) {}
  void operator()(const char*, std::string&, const Choices& = {}) {}
  template <class E, std::size_t N>
  void operator()(const char*, E&, const Names<E, N>&) {}
  void operator()(const char* key, std::vector<double>& x, Range, const Unit& u) {
    for (std::size_t i = 0; i < x.size(); ++i) f_(prefix_ + key, x[i], Resolve(key, u), static_cast<int>(i));
  }
  void operator()(const char*, std::vector<std::string>&) {}
  template <std::size_t N>
  void operator()(const char* key, std::array<double, N>& x, Range, const Unit& u, const Labels& = {}) {
    for (std::size_t i = 0; i < N; ++i) f_(prefix_ + key, x[i], Resolve(key, u), static_cast<int>(i));
  }
  template <std::size_t N>
  void operator()(const char* key, std::array<double, N>& x, Range, const Units& u, const Labels& = {}) {
    if (u.size() != N) throw std::logic_error(prefix_ + key + ": " + std::to_string(u.size()) + " units for " +
                                              std::to_string(N) + " entries");
    for (std::size_t i = 0; i < N; ++i) f_(prefix_ + key, x[i], Resolve(key, u[i]), static_cast<int>(i));
  }
  template <class S>
  void Section(const char* key, S& s, const SectionUnits& roles = {}) {
    NumberWalker sub(f_, prefix_ + key + ".", roles);
    s.Visit(sub);
  }
  template <class S>
  void List(const char* key, std::vector<S>& list) {
    for (std::size_t i = 0; i < list.size(); ++i) Section((std::string(key) + "[" + std::to_string(i) + "]").c_str(), list[i]);
  }

 private:
  Unit Resolve(const char* key, const Unit& u) const {
    const Unit r = u.role == Unit::Role::kInputs ? roles_.inputs : u.role == Unit::Role::kOutputs ? roles_.outputs : u;
    if (r.role != Unit::Role::kOwn) {
      throw std::logic_error(prefix_ + key + ": a field in its host's units, in a section that names none");
    }
    return r;
  }

  F& f_;
  std::string prefix_;
  SectionUnits roles_;
};

// Calls f on every number of p (see NumberWalker).
template <class P, class F>
void ForEachNumber(P& p, F&& f) {
  NumberWalker<std::remove_reference_t<F>> walker(f);
  p.Visit(walker);
}

}  // namespace mmc
