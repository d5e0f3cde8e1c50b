// The scenario sections of a list of registry entries (compensators, backends): each
// entry E gives `using Params` (a struct with Visit) and `kSection`, its key at the
// scenario's top level, or nullptr for an entry with no section of its own.
#pragma once

#include <tuple>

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

}  // namespace mmc
