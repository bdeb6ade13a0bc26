// Eq. 3: full Coulomb friction against the sliding, f_t = -sign(v_t) mu f_n (0 at v_t = 0).
#pragma once
#include <string>

#include "model/laws/params.hpp"
#include "base/simd4.hpp"

namespace shearcell {

struct CoulombFriction {
  static constexpr const char* name = "coulomb";
  static constexpr const char* doc = "Eq. 3: f_t = -sign(v_t) mu f_n";
  static constexpr bool has_history = false;
  template <class T, class P>
  static T force(const P&, double mu, T fn, T vt, T&, double) {
    const T c = T(mu) * fn;
    return select(vt > T(0.0), -c, select(vt < T(0.0), c, T(0.0)));
  }
  template <class P>
  static std::string check(const P&) {
    return "";
  }
};

}  // namespace shearcell
