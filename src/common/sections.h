// What registries of entries (compensators, backends, plants) share. Each entry E gives
// `using Params` (a struct with Visit) and `kSection`, its key at the scenario's top
// level, or nullptr for an entry with no section of its own; an entry chosen by name
// gives `kName` too.
#pragma once

#include <string>
#include <tuple>
#include <type_traits>

#include "common/config.h"

namespace mmc {

template <class... E>
struct SectionList {
  std::tuple<typename E::Params...> sections;

  template <class V>
  void Visit(V& v) {
    (VisitOne<E>(v), ...);
  }
  template <class T>
  T& get() {
    return std::get<T>(sections);
  }
  template <class T>
  const T& get() const {
    return std::get<T>(sections);
  }

 private:
  template <class Q, class V>
  void VisitOne(V& v) {
    if constexpr (Q::kSection != nullptr) v.Section(Q::kSection, get<typename Q::Params>());
  }
};

// A list of entries chosen by name (backends, plants): the names, the dispatch, and what
// every such entry gives: its capabilities (kCapabilities) and its checks (Check).
template <class... E>
struct NamedEntries {
  // The names, in the list's order.
  static Choices Names() { return {E::kName...}; }

  // Throws ConfigError naming `field` and the allowed names unless `name` is an entry's.
  static void CheckName(const std::string& name, const std::string& source, const std::string& field) {
    ParamChecker checker(source);
    checker(field.c_str(), name, Names());
  }

  // Calls f(std::type_identity<Q>{}) for the entry Q named `name`; false for none.
  template <class F>
  static bool Dispatch(const std::string& name, F&& f) {
    return ((name == E::kName ? (f(std::type_identity<E>{}), true) : false) || ...);
  }

  // The kCapabilities of the entry named `name`, or default ones for none.
  static auto CapabilitiesOf(const std::string& name) {
    std::common_type_t<std::remove_cv_t<decltype(E::kCapabilities)>...> c{};
    Dispatch(name, [&]<class Q>(std::type_identity<Q>) { c = Q::kCapabilities; });
    return c;
  }

  // Q::Check(its section of `sections`, setup) for the entry Q named `name`.
  template <class Setup>
  static void Check(const std::string& name, SectionList<E...>& sections, const Setup& setup) {
    Dispatch(name, [&]<class Q>(std::type_identity<Q>) { Q::Check(sections.template get<typename Q::Params>(), setup); });
  }
};

}  // namespace mmc
