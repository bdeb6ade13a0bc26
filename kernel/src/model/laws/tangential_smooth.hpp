// Coulomb friction smoothed over a slip speed of its own: f_t = -mu f_n v_t / sqrt(v_t^2 + v_s^2).
// Viscous for |v_t| << v_s (slope mu f_n / v_s), Coulomb's -sign(v_t) mu f_n for |v_t| >> v_s,
// and smooth in between (no kink where the regularized law of Eq. 4 switches), so it never
// reaches the Coulomb limit: at v_t = v_s the force is mu f_n / sqrt(2).
#pragma once
#include <array>
#include <string>

#include "model/laws/params.hpp"
#include "base/simd4.hpp"

namespace shearcell {

struct SmoothCoulombFriction {
  static constexpr const char* name = "smooth";
  static constexpr const char* doc = "f_t = -mu f_n v_t / sqrt(v_t^2 + v_smooth^2): viscous below v_smooth, Coulomb above";
  static constexpr bool has_history = false;

  struct Params {
    double v_smooth = 1e-3;  // m s-1, a tenth of the paper's inner-wall speed
  };
  static constexpr std::array<LawKey<Params>, 1> keys{
      {{"v_smooth", &Params::v_smooth, "m s-1", 0.0, true,
        "slip speed of the smooth law: its force there is mu f_n / sqrt(2)"}}};

  template <class T, class P>
  static T force(const P& p, double mu, T fn, T vt, T&, double) {
    const double vs = p.template of<SmoothCoulombFriction>().v_smooth;
    return -T(mu) * fn * vt / vsqrt(vt * vt + T(vs * vs));
  }
  template <class P>
  static std::string check(const P&) {
    return "";
  }
};

}  // namespace shearcell
