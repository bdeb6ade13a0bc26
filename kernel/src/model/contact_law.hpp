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
//
// T is double (one contact) or V4 (four contacts, simd4.hpp); the code is branch-free so
// that both evaluate the same operations in the same order.
#pragma once
#include "numerics/simd4.hpp"

namespace shearcell {

enum class NormalLaw { Paper, Clamp };
enum class TangentialLaw { None, Regularized, Coulomb, Spring };

struct ContactParams {
  double k_n = 352.1;
  double gamma_n = 0.19;
  double gamma_t = 0.15;
  double k_t = 0.0;
};

template <NormalLaw NL, class T>
inline T normal_force(const ContactParams& p, T delta, T vn) {
  const T el = T(p.k_n) * delta;
  const T total = el + T(p.gamma_n) * vn;
  if constexpr (NL == NormalLaw::Paper) {
    return select(total < T(0.0), el, total);
  } else {
    return select(total < T(0.0), T(0.0), total);
  }
}

// xi is the contact's spring elongation; it is read and written only by the Spring law.
template <TangentialLaw TL, class T>
inline T tangential_force(const ContactParams& p, double mu, T fn, T vt, T& xi, double dt) {
  if constexpr (TL == TangentialLaw::None) {
    (void)p; (void)mu; (void)fn; (void)vt; (void)xi; (void)dt;
    return T(0.0);
  } else if constexpr (TL == TangentialLaw::Regularized) {
    (void)xi; (void)dt;
    const T cap = T(mu) * fn;
    return -vmin(vmax(T(p.gamma_t) * vt, -cap), cap);
  } else if constexpr (TL == TangentialLaw::Coulomb) {
    (void)xi; (void)dt;
    const T c = T(mu) * fn;
    return select(vt > T(0.0), -c, select(vt < T(0.0), c, T(0.0)));
  } else {
    xi = xi + vt * T(dt);
    const T cap = T(mu) * fn;
    const T f = -T(p.k_t) * xi;
    const auto slips = vabs(f) > cap;
    const T s = select(xi > T(0.0), T(1.0), T(-1.0));
    xi = select(slips, s * cap / T(p.k_t), xi);
    return select(slips, -s * cap, f);
  }
}

template <class T>
struct ContactForceT {
  T fn;  // normal force magnitude, repulsive >= 0
  T ft;  // tangential force on i along t
};
using ContactForce = ContactForceT<double>;

// One contact: unit normal n from i towards j, overlap delta > 0, relative velocity of the
// centres (v_i - v_j) and the spin term w_i a_i + w_j a_j (for a wall: its surface speed is
// folded into v_j and the term is w_i a_i).
// T is deduced from xi alone, so that plain numbers can be passed for the rest.
template <class T>
struct Same {
  using type = T;
};

// The same from the overlap and the normal and tangential relative speeds.
template <NormalLaw NL, TangentialLaw TL, class T>
inline ContactForceT<T> contact_force_nt(const ContactParams& p, double mu, typename Same<T>::type delta,
                                         typename Same<T>::type vn, typename Same<T>::type vt, T& xi, double dt) {
  const T fn = normal_force<NL>(p, delta, vn);
  const T ft = tangential_force<TL>(p, mu, fn, vt, xi, dt);
  return {fn, ft};
}

template <NormalLaw NL, TangentialLaw TL, class T>
inline ContactForceT<T> contact_force(const ContactParams& p, double mu, typename Same<T>::type nx,
                                      typename Same<T>::type ny, typename Same<T>::type delta,
                                      typename Same<T>::type vx, typename Same<T>::type vy,
                                      typename Same<T>::type spin_term, T& xi, double dt) {
  const T vn = vx * nx + vy * ny;
  const T vt = -vx * ny + vy * nx + spin_term;
  return contact_force_nt<NL, TL>(p, mu, delta, vn, vt, xi, dt);
}

}  // namespace shearcell
