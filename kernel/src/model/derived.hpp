// What the chosen contact law gives a head-on collision of reduced mass m at approach speed
// v (t_c, e_n: the law's closed form, and exact), the gamma_n for a wanted e_n, and the
// law's other properties, for the law a config chose (LawChoice): a dispatch over the lists
// of model/laws/laws.hpp, so adding a law needs nothing here.
#pragma once
#include <string>

#include "model/laws/laws.hpp"

namespace shearcell {

Collision formula_collision(const LawChoice& l, const ContactParams& p, double m, double v);
Collision exact_collision(const LawChoice& l, const ContactParams& p, double m, double v);
double gamma_for_restitution(const LawChoice& l, const ContactParams& p, double e, double m, double v);
// Why the normal law gives no collision for reduced mass m ("" when it does).
std::string collision_check(const LawChoice& l, const ContactParams& p, double m);
// Why the tangential law's parameters are unusable ("key: reason"; "" when they are fine).
std::string tangential_check(const LawChoice& l, const ContactParams& p);
bool has_history(const LawChoice& l);
bool speed_dependent(const LawChoice& l);  // t_c depends on the impact speed
// Fills every law's derived parameters from the given ones (each law's resolve(), in list
// order), chosen or not: a law's block is then what the key table's values give it.
void resolve_law_params(ContactParams& p);
double elastic_energy(const LawChoice& l, const ContactParams& p, double delta);

}  // namespace shearcell
