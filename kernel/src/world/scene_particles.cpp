#include "world/scene_particles.hpp"

#include <algorithm>
#include <cmath>

namespace shearcell {

namespace {
using namespace scene_detail;
}  // namespace

void ParticlesScene::check(const Config& c) const {
  for (std::size_t i = 0; i < c.particles.size(); ++i)
    if (c.particles[i].species >= static_cast<int>(c.species.size()))
      throw ConfigError("particles[" + std::to_string(i) + "].species: no such species");
}

void ParticlesScene::derive(Config& c) const {
  resolve_shear_time(c);
  c.derived["n_disks"] = c.particles.size();
}

// The species pairs (reported, as for couette, but no disk need have a species' mass), and
// every pair of the listed disks by distinct mass, with the rings and their bumps when
// present: those set dt, so an explicit mass far from the species' is resolved too.
std::vector<ContactPair> ParticlesScene::pairs(const Config& c) const {
  const bool bumps = c.walls_enabled && (c.inner.bump_radius > 0 || c.outer.bump_radius > 0);
  std::vector<ContactPair> out = species_pairs(c, bumps, false);
  // One disk per distinct mass (the first), and whether that mass occurs twice.
  std::vector<std::size_t> order(c.particles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return c.particles[a].mass < c.particles[b].mass; });
  std::vector<std::pair<std::size_t, bool>> distinct;  // (particle, mass repeated)
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (!distinct.empty() && c.particles[order[k]].mass == c.particles[distinct.back().first].mass)
      distinct.back().second = true;
    else
      distinct.push_back({order[k], false});
  }
  auto key = [&](std::size_t i) {
    const ParticleSpec& p = c.particles[i];
    const std::string me = "particles[" + std::to_string(i) + "]";
    if (p.mass != mass_of(c, p.species, p.radius)) return me + ".mass";
    return c.mass_model == MassModel::Weight ? "species[" + std::to_string(p.species) + "].weight" : me + ".radius";
  };
  auto name = [](std::size_t i) { return "particles[" + std::to_string(i) + "]"; };
  for (std::size_t a = 0; a < distinct.size(); ++a) {
    const std::size_t i = distinct[a].first;
    const double mi = c.particles[i].mass;
    if (distinct[a].second) out.push_back({name(i) + "-" + name(i), reduced(mi, mi), key(i), false, true});
    for (std::size_t b = a + 1; b < distinct.size(); ++b) {
      const std::size_t j = distinct[b].first;
      out.push_back({name(i) + "-" + name(j), reduced(mi, c.particles[j].mass), key(i), false, true});
    }
    if (c.walls_enabled) out.push_back({name(i) + "-wall", mi, key(i), false, true});
    if (bumps) out.push_back({name(i) + "-bump", mi, key(i), false, true});
  }
  return out;
}

// The two fastest disks head-on, or the fastest against a turning ring's surface.
double ParticlesScene::impact_speed(const Config& c) const {
  double v1 = 0, v2 = 0;  // the two largest speeds
  for (const auto& p : c.particles) {
    const double v = std::hypot(p.vx, p.vy);
    if (v > v1) v2 = v1, v1 = v;
    else if (v > v2) v2 = v;
  }
  double v = v1 + v2;
  if (c.walls_enabled)
    v = std::max(v, v1 + std::max(std::abs(c.inner.omega) * c.inner.radius, std::abs(c.outer.omega) * c.outer.radius));
  return v;
}

Schedule ParticlesScene::build(World& w) const {
  const Config& c = w.cfg;
  w.d.resize(c.particles.size());
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    const ParticleSpec& p = c.particles[i];
    w.d.x[i] = p.x;
    w.d.y[i] = p.y;
    w.d.vx[i] = p.vx;
    w.d.vy[i] = p.vy;
    w.d.w[i] = p.spin;
    w.d.radius[i] = p.radius;
    w.d.species[i] = p.species;
    set_mass(w, i, p.mass);
  }
  const Schedule s = schedule(c);
  finish_world(w, s, c.outer.radius);
  return s;
}

// No preparation: the run is one phase, "shear" (protocol.shear_time long; snapshot times count
// from its start, t = 0, and rings, when present, turn from it). With rings, the region inside
// the outer one; without, the disks' start with a metre to spare (a disk that leaves it still
// has a cell, clamped at the edge).
Schedule ParticlesScene::schedule(const Config& c) const {
  Schedule s;
  s.end = c.shear_time;
  s.phases = {{kShear, 0.0, s.end}};
  s.extent = c.outer.radius + 4 * c.lattice_spacing;
  if (!c.walls_enabled)
    for (const ParticleSpec& p : c.particles) s.extent = std::max(s.extent, std::max(std::abs(p.x), std::abs(p.y)) + 1.0);
  return s;
}

void ParticlesScene::set_boundaries(World& w, const Schedule& s, double t) const { rotate_rings(w, s.start_of(kShear), t); }

}  // namespace shearcell
