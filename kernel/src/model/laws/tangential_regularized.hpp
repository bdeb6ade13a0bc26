// Eq. 4: viscous below the Coulomb limit, f_t = -sign(v_t) min(gamma_t |v_t|, mu f_n).
#pragma once
#include <string>

#include "model/laws/params.hpp"
#include "base/simd4.hpp"

namespace shearcell {

struct RegularizedFriction {
  static constexpr const char* name = "regularized";
  static constexpr const char* doc = "Eq. 4: f_t = -sign(v_t) min(gamma_t |v_t|, mu f_n)";
  static constexpr bool has_history = false;
  template <class T>
  static T force(const ContactParams& p, double mu, T fn, T vt, T&, double) {
    const T cap = T(mu) * fn;
    return -vmin(vmax(T(p.gamma_t) * vt, -cap), cap);
  }
  static std::string check(const ContactParams&) { return ""; }
};

}  // namespace shearcell
