// The contact laws, as three lists of types: the elastic normal force, the dashpot's rule,
// and the tangential force. A contact's law is one of each (Law<E, D, T>), chosen by
// contact.elastic_law, contact.normal_law and contact.tangential_law; the lists drive the
// choices of those keys (io/keys.cpp), the dispatch to a specialised force pass
// (run/stepper.cpp), the derived t_c and e_n (io/config.cpp) and the resolved config.
//
// Adding a law: one file here defining its type, one entry in its list below, one test. A
// law with parameters of its own declares them, with their keys, in its file (params.hpp);
// the key table and the force pass take them from the lists.
//
// What each kind provides (T is double, or V4 for four contacts at once: the same
// operations in the same order, so both widths give the same bits):
// Every function reads the run's parameters p (ContactParams below; a template argument, as
// the laws are declared before it): the normal pair p.k_n, p.gamma_n, and a law's own block
// p.template of<Law>().
//  elastic  E: name, doc, unit (of k_n);
//              T force(p, delta)                 repulsive for delta > 0
//              double energy(p, delta)           the work stored at overlap delta
//              Collision formula(p, m, v)        the closed-form t_c, e_n (NaN: none) of a
//                                                head-on collision of reduced mass m at speed v
//              Collision exact<D>(p, m, v)       the same solved exactly for dashpot rule D
//              double gamma_for(p, e, m, v)      gamma_n giving restitution e
//              std::string check(p, m)           why no collision is defined ("" if it is)
//              bool speed_dependent              whether t_c depends on v
//  damping  D: name, doc; T total(p, elastic, vn)  the normal force, vn > 0 approaching
//  tangential: name, doc; has_history (a spring elongation per contact);
//              T force(p, mu, fn, vt, xi, dt)    xi: the elongation, read and written only
//                                                with history; std::string check(p)
#pragma once
#include <cstddef>

#include "model/table_ii.hpp"

#include "model/laws/damping_clamp.hpp"
#include "model/laws/damping_paper.hpp"
#include "model/laws/elastic_hertz.hpp"
#include "model/laws/elastic_linear.hpp"
#include "model/laws/params.hpp"
#include "model/laws/tangential_coulomb.hpp"
#include "model/laws/tangential_none.hpp"
#include "model/laws/tangential_regularized.hpp"
#include "model/laws/tangential_smooth.hpp"
#include "model/laws/tangential_spring.hpp"
#include "base/type_list.hpp"

namespace shearcell {

// The lists, in the order of their keys' choices (the defaults are in io/keys.cpp).
using ElasticLaws = TypeList<LinearSpring, HertzSpring>;
using DampingLaws = TypeList<PaperDashpot, ClampDashpot>;
using TangentialLaws =
    TypeList<NoTangential, RegularizedFriction, CoulombFriction, TangentialSpring, SmoothCoulombFriction>;

// The parameters of a run's contact laws (keys contact.*). k_n and gamma_n are the normal
// contact's, shared by the elastic law and the dashpot rule: Table II gives them as a pair,
// t_c and e_n follow from both, and contact.e_n sets gamma_n through the elastic law's
// collision. Every other parameter belongs to one law, in its block of `own`.
template <class... Lists>
struct ParamsOfLists;
template <class... E, class... D, class... T>
struct ParamsOfLists<TypeList<E...>, TypeList<D...>, TypeList<T...>> {
  using type = ParamSet<E..., D..., T...>;
};
using LawParamSet = typename ParamsOfLists<ElasticLaws, DampingLaws, TangentialLaws>::type;

struct ContactParams {
  double k_n = table_ii::kStiffness;         // elastic stiffness (unit set by the elastic law)
  double gamma_n = table_ii::kNormalDamping;  // normal dashpot, kg s-1
  LawParamSet own;

  template <class L>
  const law_params_t<L>& of() const {
    return own.template of<L>();
  }
  template <class L>
  law_params_t<L>& of() {
    return own.template of<L>();
  }
};

// The law of a run, as indices into the three lists (what the config chose).
struct LawChoice {
  std::size_t elastic = 0, damping = 0, tangential = 1;
};

// One contact's law.
template <class E, class D, class T>
struct Law {
  using Elastic = E;
  using Damping = D;
  using Tangential = T;
  static constexpr bool has_history = T::has_history;
};

}  // namespace shearcell
