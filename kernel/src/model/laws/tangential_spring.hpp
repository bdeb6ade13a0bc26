// Eqs. 5-6 (Cundall-Strack): a tangential spring on the accumulated slip xi,
// xi += v_t dt, f_t = -sign(xi) min(k_t |xi|, mu f_n); at the Coulomb limit xi is dragged to
// |xi| = mu f_n / k_t (not cut). In 2-D the spring is a scalar along t, so it stays
// tangential as the contact turns. The only law with history: one xi per contact.
#pragma once
#include <array>
#include <string>

#include "model/laws/params.hpp"
#include "base/simd4.hpp"

namespace shearcell {

struct TangentialSpring {
  static constexpr const char* name = "spring";
  static constexpr const char* doc = "Eqs. 5-6: a spring k_t = alpha k_n on the slip, capped at mu f_n (Cundall-Strack)";
  static constexpr bool has_history = true;

  struct Params {
    double alpha = 0.5;  // the paper's value
    double k_t = 0.0;    // N m-1, resolved: alpha k_n
  };
  static constexpr std::array<LawKey<Params>, 1> keys{
      {{"alpha", &Params::alpha, "", 0.0, false, "k_t = alpha k_n, Eq. 5; the spring needs alpha > 0"}}};
  template <class P>
  static void resolve(const P& p, Params& own) {
    own.k_t = own.alpha * p.k_n;
  }

  template <class T, class P>
  static T force(const P& p, double mu, T fn, T vt, T& xi, double dt) {
    const double k_t = p.template of<TangentialSpring>().k_t;
    xi = xi + vt * T(dt);
    const T cap = T(mu) * fn;
    const T f = -T(k_t) * xi;
    const auto slips = vabs(f) > cap;
    const T s = select(xi > T(0.0), T(1.0), T(-1.0));
    xi = select(slips, s * cap / T(k_t), xi);
    return select(slips, -s * cap, f);
  }
  template <class P>
  static std::string check(const P& p) {
    return p.template of<TangentialSpring>().k_t > 0
               ? ""
               : std::string("contact.") + keys[0].key + ": must be > 0 with tangential_law \"spring\" (k_t = alpha k_n)";
  }
};

}  // namespace shearcell
