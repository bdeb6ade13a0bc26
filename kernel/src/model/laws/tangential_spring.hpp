// Eqs. 5-6 (Cundall-Strack): a tangential spring on the accumulated slip xi,
// xi += v_t dt, f_t = -sign(xi) min(k_t |xi|, mu f_n); at the Coulomb limit xi is dragged to
// |xi| = mu f_n / k_t (not cut). In 2-D the spring is a scalar along t, so it stays
// tangential as the contact turns. The only law with history: one xi per contact.
#pragma once
#include <string>

#include "model/laws/params.hpp"
#include "base/simd4.hpp"

namespace shearcell {

struct TangentialSpring {
  static constexpr const char* name = "spring";
  static constexpr const char* doc = "Eqs. 5-6: a spring k_t = alpha k_n on the slip, capped at mu f_n (Cundall-Strack)";
  static constexpr bool has_history = true;
  template <class T>
  static T force(const ContactParams& p, double mu, T fn, T vt, T& xi, double dt) {
    xi = xi + vt * T(dt);
    const T cap = T(mu) * fn;
    const T f = -T(p.k_t) * xi;
    const auto slips = vabs(f) > cap;
    const T s = select(xi > T(0.0), T(1.0), T(-1.0));
    xi = select(slips, s * cap / T(p.k_t), xi);
    return select(slips, -s * cap, f);
  }
  static std::string check(const ContactParams& p) {
    return p.k_t > 0 ? "" : "contact.alpha: must be > 0 with tangential_law \"spring\" (k_t = alpha k_n)";
  }
};

}  // namespace shearcell
