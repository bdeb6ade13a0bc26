// Lists of types, and dispatch from a run-time index to a template instance: how the
// contact laws (model/laws/laws.hpp), the integrators and the scenes are chosen once per run.
#pragma once
#include <cstddef>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace shearcell {

template <class... Ts>
struct TypeList {
  static constexpr std::size_t size = sizeof...(Ts);
};

template <class T>
struct Tag {
  using type = T;
};

// Returns f(Tag<X>{}) for X the i-th type of the list (a value-initialised result if i is
// out of range).
template <class F, class... Ts>
auto visit_type(TypeList<Ts...>, std::size_t i, F&& f) {
  using R = decltype(f(Tag<std::tuple_element_t<0, std::tuple<Ts...>>>{}));
  R out{};
  std::size_t k = 0;
  ((k++ == i ? (void)(out = f(Tag<Ts>{})) : (void)0), ...);
  return out;
}

// {name, doc} of every type of a list, in order.
template <class... Ts>
std::vector<std::pair<std::string, std::string>> names_of(TypeList<Ts...>) {
  return {{Ts::name, Ts::doc}...};
}

// The index of X in the list (the list's size if X is not in it).
template <class X, class... Ts>
constexpr std::size_t index_of(TypeList<Ts...>) {
  std::size_t i = 0, k = 0;
  ((std::is_same_v<X, Ts> ? (void)(i = k) : (void)0, ++k), ...);
  return (std::is_same_v<X, Ts> || ...) ? i : sizeof...(Ts);
}

// f(Tag<X>{}) for every type of the list, in order.
template <class F, class... Ts>
void for_each_type(TypeList<Ts...>, F&& f) {
  (f(Tag<Ts>{}), ...);
}

}  // namespace shearcell
