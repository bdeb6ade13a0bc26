// The contact law of the paper (Sec. II), as a pure evaluator: given the geometry and the
// relative motion at one contact, return the normal and tangential force. It knows nothing
// about neighbour tables or walls, so it is testable alone and shared by every loop.
//
//   normal (Eq. 1-2):   f_n = k_n delta + gamma_n v_n,   v_n = (v_i - v_j) . n  (> 0 approaching)
//       Paper:  if f_n < 0 the dissipative part is dropped (f_n = k_n delta);
//       Clamp:  if f_n < 0 the total is set to 0.
//   tangential, along t = (-n_y, n_x), v_t = (v_i - v_j) . t + w_i a_i + w_j a_j:
//       Regularized (Eq. 4): f_t = -sign(v_t) min(gamma_t |v_t|, mu f_n)
//       Coulomb     (Eq. 3): f_t = -sign(v_t) mu f_n
//       Spring      (Eq. 5-6): xi += v_t dt; f_t = -sign(xi) min(k_t |xi|, mu f_n); at the
//                   Coulomb limit xi is dragged to |xi| = mu f_n / k_t (not cut).
//   The force on i is  -f_n n + f_t t;  on j the opposite. Torques: a_i f_t on i, a_j f_t on j.
// In 2-D the tangential direction is a scalar along t, so a spring kept as a scalar stays
// tangential as the contact turns.
#pragma once
#include <algorithm>
#include <cmath>

namespace shearcell {

enum class NormalLaw { Paper, Clamp };
enum class TangentialLaw { None, Regularized, Coulomb, Spring };

struct ContactParams {
  double k_n = 352.1;
  double gamma_n = 0.19;
  double gamma_t = 0.15;
  double k_t = 0.0;
};

template <NormalLaw NL>
inline double normal_force(const ContactParams& p, double delta, double vn) {
  const double el = p.k_n * delta;
  const double total = el + p.gamma_n * vn;
  if constexpr (NL == NormalLaw::Paper) {
    return total < 0.0 ? el : total;
  } else {
    return total < 0.0 ? 0.0 : total;
  }
}

// xi is the contact's spring elongation; it is read and written only by the Spring law.
template <TangentialLaw TL>
inline double tangential_force(const ContactParams& p, double mu, double fn, double vt,
                               double& xi, double dt) {
  if constexpr (TL == TangentialLaw::None) {
    (void)p; (void)mu; (void)fn; (void)vt; (void)xi; (void)dt;
    return 0.0;
  } else if constexpr (TL == TangentialLaw::Regularized) {
    (void)xi; (void)dt;
    const double cap = mu * fn;
    return -std::min(std::max(p.gamma_t * vt, -cap), cap);
  } else if constexpr (TL == TangentialLaw::Coulomb) {
    (void)xi; (void)dt;
    return vt > 0.0 ? -mu * fn : (vt < 0.0 ? mu * fn : 0.0);
  } else {
    xi += vt * dt;
    const double cap = mu * fn;
    const double f = -p.k_t * xi;
    if (std::abs(f) <= cap) return f;
    const double s = xi > 0.0 ? 1.0 : -1.0;
    xi = s * cap / p.k_t;
    return -s * cap;
  }
}

struct ContactForce {
  double fn;  // normal force magnitude, repulsive >= 0
  double ft;  // tangential force on i along t
};

// One contact: unit normal n from i towards j, overlap delta > 0, relative velocity of the
// centres (v_i - v_j) and the spin term w_i a_i + w_j a_j (for a wall: its surface speed is
// folded into v_j and the term is w_i a_i).
template <NormalLaw NL, TangentialLaw TL>
inline ContactForce contact_force(const ContactParams& p, double mu, double nx, double ny,
                                  double delta, double vx, double vy, double spin_term,
                                  double& xi, double dt) {
  const double vn = vx * nx + vy * ny;
  const double vt = -vx * ny + vy * nx + spin_term;
  const double fn = normal_force<NL>(p, delta, vn);
  const double ft = tangential_force<TL>(p, mu, fn, vt, xi, dt);
  return {fn, ft};
}

}  // namespace shearcell
