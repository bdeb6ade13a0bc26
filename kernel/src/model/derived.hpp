// Contact time and restitution of the linear spring-dashpot (Sec. II): the paper's
// formulas for the free damped oscillator, and the exact values for the normal law in use
// (a contact ends when the overlap closes, and the law never attracts).
#pragma once
#include "model/contact_law.hpp"

namespace shearcell {

struct Collision {
  double t_c;
  double e_n;
};

// Paper: omega = sqrt(k/m - (gamma/2m)^2), t_c = pi / omega, e_n = exp(-gamma t_c / 2m).
Collision linear_oscillator(double k_n, double gamma_n, double m_eff);

// Exact head-on collision under the given normal law (analytic, piecewise).
Collision head_on(NormalLaw law, double k_n, double gamma_n, double m_eff);

// gamma_n that gives restitution e under the paper's formula.
double gamma_for_restitution(double k_n, double e, double m_eff);

inline double critical_damping(double k_n, double m_eff) { return 2.0 * std::sqrt(k_n * m_eff); }

}  // namespace shearcell
