#include "world/config.hpp"

#include <cmath>

#include "model/derived.hpp"

namespace shearcell {

double Config::scene_number(const std::string& path) const {
  const auto it = scene_numbers.find(path);
  if (it == scene_numbers.end()) throw std::logic_error("the scene reads " + path + ", a key the table did not give it");
  return it->second;
}

double small_diameter(const Config& c) { return c.species.front().diameter; }

LawChoice preparation_laws(const Config& c) {
  LawChoice l = c.laws;
  if (c.prep_tangential > 0) l.tangential = c.prep_tangential - 1;
  return l;
}

bool needs_history(const Config& c) { return has_history(c.laws) || has_history(preparation_laws(c)); }

double mass_of(const Config& c, int species, double radius) {
  if (c.mass_model == MassModel::Weight) return c.species.at(species).weight / c.gravity;
  return c.density * c.height * M_PI * radius * radius;
}

}  // namespace shearcell
