// The paper's linear spring (Eq. 1): f = k_n delta, k_n in N m-1. With the dashpot gamma_n
// the contact is a damped oscillator of reduced mass m: the paper's formulas (Sec. II)
//   omega = sqrt(k_n/m - (gamma_n/2m)^2), t_c = pi/omega, e_n = exp(-gamma_n t_c / 2m),
// and the exact head-on collision for each dashpot rule (analytic, piecewise: the dashpot
// rule changes the force where k_n x + gamma_n x' turns zero).
#pragma once
#include <cmath>
#include <string>
#include <type_traits>

#include "model/laws/damping_clamp.hpp"
#include "model/laws/damping_paper.hpp"
#include "model/laws/head_on.hpp"
#include "base/number_text.hpp"
#include "model/laws/params.hpp"

namespace shearcell {

struct LinearSpring {
  static constexpr const char* name = "linear";
  static constexpr const char* doc = "Eq. 1: f = k_n delta (k_n in N m-1)";
  static constexpr const char* unit = "N m-1";
  static constexpr bool speed_dependent = false;

  template <class T, class P>
  static T force(const P& p, T delta) {
    return T(p.k_n) * delta;
  }
  template <class P>
  static double energy(const P& p, double delta) { return 0.5 * p.k_n * delta * delta; }

  static Collision oscillator(double k, double g, double m) {
    const double eta = g / (2 * m);
    const double w = std::sqrt(k / m - eta * eta);
    const double tc = M_PI / w;
    return {tc, std::exp(-eta * tc)};
  }
  template <class P>
  static Collision formula(const P& p, double m, double) { return oscillator(p.k_n, p.gamma_n, m); }

  template <class P>
  static std::string check(const P& p, double m) {
    const double crit = 2.0 * std::sqrt(p.k_n * m);
    if (p.gamma_n < crit) return "";
    return "gamma_n = " + number_text(p.gamma_n) + " kg/s is at or above critical damping (" + number_text(crit) +
           "): the paper's t_c = pi / omega has no real omega there, and dt derives from it";
  }

  // gamma_n that gives restitution e under the paper's formula:
  // eta t_c = -ln e with t_c = pi / sqrt(w0^2 - eta^2)  =>  eta = -ln e w0 / sqrt(pi^2 + ln^2 e).
  template <class D, class P>
  static double gamma_for(const P& p, double e, double m, double) {
    const double l = std::log(e);
    const double eta = -l * std::sqrt(p.k_n / m) / std::sqrt(M_PI * M_PI + l * l);
    return 2 * m * eta;
  }

  // Overlap x(t) = (v/w) e^{-eta t} sin(w t) while the damped law holds; the force
  // k x + g x' turns zero at w t1 = pi - atan(2 eta w / (w0^2 - 2 eta^2)). After t1: the
  // paper's rule leaves the undamped spring until x = 0; the clamp leaves free flight.
  template <class D, class P>
  static Collision exact(const P& p, double m, double v) {
    const double k = p.k_n, g = p.gamma_n;
    if (g == 0) return oscillator(k, 0, m);
    if constexpr (!std::is_same_v<D, PaperDashpot> && !std::is_same_v<D, ClampDashpot>) {
      return numeric_head_on<LinearSpring, D>(p, m, v, oscillator(k, g, m).t_c);
    } else {
      (void)v;
      const double eta = g / (2 * m);
      const double w0 = std::sqrt(k / m);
      const double w = std::sqrt(w0 * w0 - eta * eta);
      const double phase = M_PI - std::atan2(2 * eta * w, w0 * w0 - 2 * eta * eta);
      const double t1 = phase / w;
      // In units of the approach speed (the law is linear, so t_c and e_n do not depend on it).
      const double x1 = 1.0 / w * std::exp(-eta * t1) * std::sin(w * t1);
      const double xd1 = std::exp(-eta * t1) * (std::cos(w * t1) - eta / w * std::sin(w * t1));
      if constexpr (std::is_same_v<D, ClampDashpot>) {
        return {t1 + x1 / -xd1, -xd1};
      } else {
        // Undamped: x = A cos(w0 (t - t1)) + B sin(w0 (t - t1)), A = x1, B = xd1 / w0 (< 0).
        const double amp = std::sqrt(x1 * x1 + xd1 * xd1 / (w0 * w0));
        const double t2 = std::atan2(x1, -xd1 / w0) / w0;  // time from t1 until x = 0
        return {t1 + t2, amp * w0};
      }
    }
  }
};

}  // namespace shearcell
