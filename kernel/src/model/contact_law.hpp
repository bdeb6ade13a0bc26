// The contact law (Sec. II) as a pure evaluator: given the overlap and the relative motion
// at one contact, the normal and tangential force. It knows nothing about neighbour tables
// or walls, so it is testable alone and shared by every loop. A law is one elastic force,
// one dashpot rule and one tangential force, each a type of model/laws/ (laws.hpp lists
// them):
//
//   normal:      f_n = D::total(E::force(delta), v_n),  v_n = (v_i - v_j) . n  (> 0 approaching)
//                e.g. linear (Eq. 1) + paper's dashpot (Eq. 2): k_n delta + gamma_n v_n, the
//                dashpot dropped where the sum would attract
//   tangential:  along t = (-n_y, n_x), v_t = (v_i - v_j) . t + w_i a_i + w_j a_j:
//                f_t = T::force(mu, f_n, v_t, xi, dt)  (Eqs. 3-6; xi: spring elongation)
//   The force on i is  -f_n n + f_t t;  on j the opposite. Torques: a_i f_t on i, a_j f_t on j.
//
// T is double (one contact) or V4 (four contacts, simd4.hpp); the code is branch-free so
// that both evaluate the same operations in the same order.
#pragma once
#include "model/laws/laws.hpp"
#include "base/simd4.hpp"

namespace shearcell {

template <class L, class T>
inline T normal_force(const ContactParams& p, T delta, T vn) {
  return L::Damping::total(p, L::Elastic::template force<T>(p, delta), vn);
}

// xi is the contact's spring elongation; it is read and written only by laws with history.
template <class L, class T>
inline T tangential_force(const ContactParams& p, double mu, T fn, T vt, T& xi, double dt) {
  return L::Tangential::template force<T>(p, mu, fn, vt, xi, dt);
}

template <class T>
struct ContactForceT {
  T fn;  // normal force magnitude, repulsive >= 0
  T ft;  // tangential force on i along t
};
using ContactForce = ContactForceT<double>;

// T is deduced from xi alone, so that plain numbers can be passed for the rest.
template <class T>
struct Same {
  using type = T;
};

// One contact from the overlap and the normal and tangential relative speeds.
template <class L, class T>
inline ContactForceT<T> contact_force_nt(const ContactParams& p, double mu, typename Same<T>::type delta,
                                         typename Same<T>::type vn, typename Same<T>::type vt, T& xi, double dt) {
  const T fn = normal_force<L, T>(p, delta, vn);
  const T ft = tangential_force<L, T>(p, mu, fn, vt, xi, dt);
  return {fn, ft};
}

// One contact: unit normal n from i towards j, overlap delta > 0, relative velocity of the
// centres (v_i - v_j) and the spin term w_i a_i + w_j a_j (for a wall: its surface speed is
// folded into v_j and the term is w_i a_i).
template <class L, class T>
inline ContactForceT<T> contact_force(const ContactParams& p, double mu, typename Same<T>::type nx,
                                      typename Same<T>::type ny, typename Same<T>::type delta,
                                      typename Same<T>::type vx, typename Same<T>::type vy,
                                      typename Same<T>::type spin_term, T& xi, double dt) {
  const T vn = vx * nx + vy * ny;
  const T vt = -vx * ny + vy * nx + spin_term;
  return contact_force_nt<L>(p, mu, delta, vn, vt, xi, dt);
}

}  // namespace shearcell
