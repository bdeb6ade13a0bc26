// A head-on collision under any normal law, solved numerically: m x'' = -f_n(x, x') while
// the overlap x > 0, from x = 0 at approach speed v. Classic RK4 with step halving where
// one step and two half steps disagree (the dashpot rules switch the force discontinuously),
// and bisection for the instant the overlap closes. Relative accuracy ~1e-10; the linear law
// checks it against its analytic solution (test_laws.cpp).
#pragma once
#include <cmath>
#include <utility>

#include "model/laws/params.hpp"

namespace shearcell {

template <class E, class D, class P>
Collision numeric_head_on(const P& p, double m, double v, double t_scale) {
  auto acc = [&](double x, double u) { return x > 0 ? -D::total(p, E::force(p, x), u) / m : 0.0; };
  auto rk4 = [&](double x, double u, double h) {
    const double a1 = acc(x, u);
    const double x2 = x + 0.5 * h * u, u2 = u + 0.5 * h * a1, a2 = acc(x2, u2);
    const double x3 = x + 0.5 * h * u2, u3 = u + 0.5 * h * a2, a3 = acc(x3, u3);
    const double x4 = x + h * u3, u4 = u + h * a3, a4 = acc(x4, u4);
    return std::pair<double, double>{x + h / 6 * (u + 2 * u2 + 2 * u3 + u4), u + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)};
  };
  const double tol_x = 1e-13 * v * t_scale, tol_u = 1e-13 * v;
  // Advances (x, u) by h, halving where the step is not converged.
  auto advance = [&](auto&& self, double& x, double& u, double h, int depth) -> void {
    const auto [x1, u1] = rk4(x, u, h);
    const auto [xa, ua] = rk4(x, u, 0.5 * h);
    const auto [x2, u2] = rk4(xa, ua, 0.5 * h);
    if (depth < 40 && (std::abs(x2 - x1) > tol_x || std::abs(u2 - u1) > tol_u)) {
      self(self, x, u, 0.5 * h, depth + 1);
      self(self, x, u, 0.5 * h, depth + 1);
      return;
    }
    x = x2;
    u = u2;
  };
  const double h = t_scale / 2000;
  double t = 0, x = 0, u = v;
  while (t < 1000 * t_scale) {
    double xn = x, un = u;
    advance(advance, xn, un, h, 0);
    if (xn <= 0 && t > 0) {  // the overlap closes within this step: bisect its length
      double lo = 0, hi = h, ue = un;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        double xm = x, um = u;
        advance(advance, xm, um, mid, 0);
        if (xm > 0) lo = mid;
        else hi = mid, ue = um;
      }
      return {t + hi, -ue / v};
    }
    t += h;
    x = xn;
    u = un;
  }
  return {INFINITY, 0.0};  // never separated
}

}  // namespace shearcell
