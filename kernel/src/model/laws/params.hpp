// What a contact law may own besides its force: parameters with their keys, and how they
// resolve. A law type may declare
//   struct Params { double x = <default>; ... };          its own values (the initialisers are
//                                                          the keys' defaults: one home)
//   static constexpr std::array<LawKey<Params>, n> keys;   one key contact.<key> per parameter
//   template <class P> static void resolve(const P& p, Params& own)   values derived from
//                                                          others (k_t = alpha k_n)
// and reads them in its evaluator as p.template of<Self>(). The key table (io/keys.cpp)
// splices every law's keys in from the lists of laws.hpp; the run's ContactParams (laws.hpp)
// carries every law's block, resolved, into the force pass. A law without parameters
// declares none of these.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "base/detect.hpp"

namespace shearcell {

// One parameter of a law: its key under contact., the field of the law's Params it fills,
// its unit (SI, ASCII), its lower bound and its meaning.
template <class Params>
struct LawKey {
  const char* key;
  double Params::*field;
  const char* unit;
  double lo;
  bool lo_open;  // lo < x (true) or lo <= x (false)
  const char* doc;
};

struct NoParams {};

namespace law_detail {
template <class L>
using params_member = typename L::Params;
template <class L>
using keys_member = decltype(L::keys);
template <class L, bool = detected_v<params_member, L>>
struct params_of {
  using type = NoParams;
};
template <class L>
struct params_of<L, true> {
  using type = typename L::Params;
};
}  // namespace law_detail

// The block of parameters law L owns (NoParams if none).
template <class L>
using law_params_t = typename law_detail::params_of<L>::type;

// L's keys, as an array (empty if it owns none).
template <class L>
constexpr auto law_keys() {
  if constexpr (detected_v<law_detail::keys_member, L>) {
    return L::keys;
  } else {
    return std::array<LawKey<law_params_t<L>>, 0>{};
  }
}

// Every law's block side by side, one slot per law type (laws with equal Params types keep
// separate slots).
template <class L>
struct ParamSlot {
  law_params_t<L> value{};
};
template <class... Ls>
struct ParamSet : ParamSlot<Ls>... {
  template <class L>
  const law_params_t<L>& of() const {
    return static_cast<const ParamSlot<L>&>(*this).value;
  }
  template <class L>
  law_params_t<L>& of() {
    return static_cast<ParamSlot<L>&>(*this).value;
  }
};

// Contact time and restitution of a head-on collision (NaN: not defined).
struct Collision {
  double t_c;
  double e_n;
};

}  // namespace shearcell
