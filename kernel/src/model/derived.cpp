#include "model/derived.hpp"

#include <type_traits>

#include "base/detect.hpp"

namespace shearcell {

namespace {

template <class F>
auto with_normal(const LawChoice& l, F&& f) {
  return visit_type(ElasticLaws{}, l.elastic, [&](auto e) {
    return visit_type(DampingLaws{}, l.damping, [&](auto d) { return f(e, d); });
  });
}

}  // namespace

Collision formula_collision(const LawChoice& l, const ContactParams& p, double m, double v) {
  return visit_type(ElasticLaws{}, l.elastic, [&](auto e) { return decltype(e)::type::formula(p, m, v); });
}

Collision exact_collision(const LawChoice& l, const ContactParams& p, double m, double v) {
  return with_normal(l, [&](auto e, auto d) {
    return decltype(e)::type::template exact<typename decltype(d)::type>(p, m, v);
  });
}

double gamma_for_restitution(const LawChoice& l, const ContactParams& p, double e_n, double m, double v) {
  return with_normal(l, [&](auto e, auto d) {
    return decltype(e)::type::template gamma_for<typename decltype(d)::type>(p, e_n, m, v);
  });
}

std::string collision_check(const LawChoice& l, const ContactParams& p, double m) {
  return visit_type(ElasticLaws{}, l.elastic, [&](auto e) { return decltype(e)::type::check(p, m); });
}

std::string tangential_check(const LawChoice& l, const ContactParams& p) {
  return visit_type(TangentialLaws{}, l.tangential, [&](auto t) { return decltype(t)::type::check(p); });
}

bool has_history(const LawChoice& l) {
  return visit_type(TangentialLaws{}, l.tangential, [](auto t) { return decltype(t)::type::has_history; });
}

bool speed_dependent(const LawChoice& l) {
  return visit_type(ElasticLaws{}, l.elastic, [](auto e) { return decltype(e)::type::speed_dependent; });
}

namespace {
template <class L>
using resolve_member = decltype(&L::template resolve<ContactParams>);

template <class List>
void resolve_list(List list, ContactParams& p) {
  for_each_type(list, [&](auto t) {
    using L = typename decltype(t)::type;
    if constexpr (detected_v<resolve_member, L>) L::resolve(p, p.template of<L>());
  });
}
}  // namespace

void resolve_law_params(ContactParams& p) {
  resolve_list(ElasticLaws{}, p);
  resolve_list(DampingLaws{}, p);
  resolve_list(TangentialLaws{}, p);
}

double elastic_energy(const LawChoice& l, const ContactParams& p, double delta) {
  return visit_type(ElasticLaws{}, l.elastic, [&](auto e) { return decltype(e)::type::energy(p, delta); });
}

}  // namespace shearcell
