// Eq. 4: viscous below the Coulomb limit, f_t = -sign(v_t) min(gamma_t |v_t|, mu f_n).
#pragma once
#include <array>
#include <string>

#include "model/laws/params.hpp"
#include "model/table_ii.hpp"
#include "base/simd4.hpp"

namespace shearcell {

struct RegularizedFriction {
  static constexpr const char* name = "regularized";
  static constexpr const char* doc = "Eq. 4: f_t = -sign(v_t) min(gamma_t |v_t|, mu f_n)";
  static constexpr bool has_history = false;

  struct Params {
    double gamma_t = table_ii::kTangentialDamping;  // kg s-1
  };
  static constexpr std::array<LawKey<Params>, 1> keys{
      {{"gamma_t", &Params::gamma_t, "kg s-1", 0.0, false, "tangential damping of the regularized law, Eq. 4"}}};

  template <class T, class P>
  static T force(const P& p, double mu, T fn, T vt, T&, double) {
    const T cap = T(mu) * fn;
    return -vmin(vmax(T(p.template of<RegularizedFriction>().gamma_t) * vt, -cap), cap);
  }
  template <class P>
  static std::string check(const P&) {
    return "";
  }
};

}  // namespace shearcell
