// A Hertzian normal spring: f = k_n delta^(3/2), k_n in N m-3/2 (for two elastic disks of
// a 3-D Hertz contact k_n = (4/3) E* sqrt(R*); the paper's disks are linear). With the
// same dashpot rules as the linear spring (gamma_n v_n, constant gamma_n).
// Undamped, a head-on collision of reduced mass m at approach speed v lasts
//   t_c = 2 I (5 m v^2 / 4 k_n)^(2/5) / v,  I = int_0^1 (1 - s^(5/2))^(-1/2) ds
//       = sqrt(pi) Gamma(2/5) / (5/2 Gamma(9/10)) = 1.47165,
// i.e. t_c = 3.2181 (m/k_n)^(2/5) v^(-1/5) (the textbook 2.868 (m^2/(R* E*^2 v))^(1/5)), e_n = 1. With damping there is no closed
// form: the exact values are solved numerically (head_on.hpp), and so is the gamma_n that
// gives a restitution e_n at that speed.
#pragma once
#include <cmath>
#include <string>

#include "model/laws/head_on.hpp"
#include "model/laws/params.hpp"
#include "base/simd4.hpp"

namespace shearcell {

struct HertzSpring {
  static constexpr const char* name = "hertz";
  static constexpr const char* doc = "f = k_n delta^(3/2) (k_n in N m-3/2); t_c depends on the impact speed";
  static constexpr const char* unit = "N m-3/2";
  static constexpr bool speed_dependent = true;

  template <class T, class P>
  static T force(const P& p, T delta) {
    // The pass masks entries with delta <= 0; the clamp keeps them finite (no NaN, no FP flag).
    return T(p.k_n) * delta * vsqrt(vmax(delta, T(0.0)));
  }
  template <class P>
  static double energy(const P& p, double delta) { return 0.4 * p.k_n * delta * delta * std::sqrt(delta); }

  // The undamped collision; e_n has no closed form with damping (NaN).
  template <class P>
  static Collision formula(const P& p, double m, double v) {
    const double I = std::sqrt(M_PI) * std::tgamma(0.4) / (2.5 * std::tgamma(0.9));
    const double delta_max = std::pow(1.25 * m * v * v / p.k_n, 0.4);
    return {2 * I * delta_max / v, p.gamma_n == 0 ? 1.0 : NAN};
  }

  template <class P>
  static std::string check(const P&, double) {
    return "";
  }

  template <class D, class P>
  static Collision exact(const P& p, double m, double v) {
    const Collision f = formula(p, m, v);
    if (p.gamma_n == 0) return f;
    return numeric_head_on<HertzSpring, D>(p, m, v, f.t_c);
  }

  // The gamma_n whose exact collision at speed v rebounds with e (bisection; e_n falls
  // with gamma_n).
  template <class D, class P>
  static double gamma_for(const P& p, double e, double m, double v) {
    P q = p;
    auto restitution = [&](double g) {
      q.gamma_n = g;
      return exact<D>(q, m, v).e_n;
    };
    double lo = 0, hi = 2 * std::sqrt(p.k_n * m) * std::pow(v, 0.25);  // a scale; widened below
    for (int k = 0; k < 60 && restitution(hi) > e; ++k) hi *= 2;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (restitution(mid) > e ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

}  // namespace shearcell
