#include "world/scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "world/scenes.hpp"

namespace shearcell {

const Phase& Schedule::phase(std::string_view name) const {
  for (const Phase& p : phases)
    if (p.name == name) return p;
  std::string have;
  for (const Phase& p : phases) have += (have.empty() ? "" : ", ") + p.name;
  throw std::logic_error("the scene's schedule has no phase \"" + std::string(name) + "\" (its phases: " +
                         (have.empty() ? "none" : have) + ")");
}

const Phase& Schedule::phase_at(double t) const {
  if (phases.empty()) throw std::logic_error("the scene's schedule has no phases");
  for (const Phase& p : phases)
    if (t < p.end) return p;
  return phases.back();
}

void Schedule::check() const {
  auto fail = [](const std::string& why) { throw std::logic_error("the scene's schedule: " + why); };
  if (phases.empty()) fail("no phases");
  double t = 0;
  for (std::size_t k = 0; k < phases.size(); ++k) {
    const Phase& p = phases[k];
    if (p.name.empty()) fail("phase " + std::to_string(k) + " has no name");
    for (std::size_t j = 0; j < k; ++j)
      if (phases[j].name == p.name) fail("two phases named " + p.name);
    if (p.start != t) fail("phase " + p.name + " does not start where the one before it ends");
    if (!(p.end >= p.start)) fail("phase " + p.name + " ends before it starts");
    t = p.end;
  }
  if (t != end) fail("the last phase does not end with the run");
  if (std::none_of(phases.begin(), phases.end(), [&](const Phase& p) { return p.name == measured; }))
    fail("the measured phase \"" + measured + "\" is not one of its phases");
}

const Scene& scene_of(const Config& c) {
  const Scene* s = visit_type(Scenes{}, c.scene, [](auto t) -> const Scene* {
    static const typename decltype(t)::type scene;
    return &scene;
  });
  if (!s) throw std::logic_error("no scene " + std::to_string(c.scene));
  return *s;
}

Schedule build_scene(World& w) {
  w.scene = &scene_of(w.cfg);
  Schedule s = w.scene->build(w);
  s.check();
  return s;
}

void set_rings(World& w, const Schedule& s, double t) { w.scene->set_boundaries(w, s, t); }

namespace scene_detail {

double uniform(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

void set_mass(World& w, std::size_t i, double mass) {
  Disks& d = w.d;
  d.mass[i] = mass;
  d.inv_mass[i] = 1.0 / mass;
  d.inv_inertia[i] = 2.0 / (mass * d.radius[i] * d.radius[i]);  // flat disk: I = m a^2 / 2
  d.weight[i] = mass * w.cfg.gravity;
}

std::vector<int> shuffled_species(const Config& c, std::mt19937_64& rng) {
  std::vector<int> labels;
  for (std::size_t k = 0; k < c.species.size(); ++k) labels.insert(labels.end(), c.species[k].count, static_cast<int>(k));
  for (std::size_t i = labels.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(uniform(rng()) * static_cast<double>(i));
    std::swap(labels[i - 1], labels[std::min(j, i - 1)]);
  }
  return labels;
}

double inner_bump_reach(const Config& c) { return c.inner.bump_radius > 0 ? c.inner.bump_radius + c.inner.bump_offset : 0; }
double outer_bump_reach(const Config& c) { return c.outer.bump_radius > 0 ? c.outer.bump_radius - c.outer.bump_offset : 0; }

void resolve_shear_time(Config& c) {
  const double w = std::max(std::abs(c.inner.omega), std::abs(c.outer.omega));
  if (c.shear_time == 0) {
    if (w == 0) throw ConfigError("protocol.shear_time: missing value: no ring rotates, so revolutions are undefined");
    c.shear_time = c.shear_revolutions * 2 * M_PI / w;
  } else {
    c.shear_revolutions = w > 0 ? c.shear_time * w / (2 * M_PI) : 0;
  }
}

bool ring_moving(const Ring& r) { return r.omega != 0 || r.radial_speed != 0; }

void turn_rings(World& w, double shear_start, double t) {
  const Config& c = w.cfg;
  const bool turning = c.rotate_in_preparation || t >= shear_start;
  w.inner.omega = turning ? c.inner.omega : 0;
  w.outer.omega = turning ? c.outer.omega : 0;
  w.inner.angle = turning ? c.inner.omega * (t - shear_start) : 0;
  w.outer.angle = turning ? c.outer.omega * (t - shear_start) : 0;
}

void place_moving_bumps(World& w, bool was_moving_inner, bool was_moving_outer, double t) {
  // Bumps of a ring at rest stay where they are; a ring that just stopped is placed once.
  if (was_moving_inner || ring_moving(w.inner) || t == 0) w.b.place(w.inner, 0);
  if (was_moving_outer || ring_moving(w.outer) || t == 0) w.b.place(w.outer, 1);
}

void rotate_rings(World& w, double shear_start, double t) {
  const bool was_moving_in = ring_moving(w.inner), was_moving_out = ring_moving(w.outer);
  w.outer.radius = w.cfg.outer.radius;
  w.outer.radial_speed = 0;
  turn_rings(w, shear_start, t);
  place_moving_bumps(w, was_moving_in, was_moving_out, t);
}

void finish_world(World& w, const Schedule& s, double outer_radius) {
  const Config& c = w.cfg;
  w.inner = make_ring(c.inner, true, c.inner.radius);
  w.outer = make_ring(c.outer, false, outer_radius);
  if (!c.walls_enabled) {
    w.inner.bump_angle0.clear();
    w.outer.bump_angle0.clear();
  }
  w.b.init(w.inner, w.outer);
  w.min_radius = *std::min_element(w.d.radius.begin(), w.d.radius.end());
  w.pairs.resize(w.d.n, w.cfg.threads);
  w.mu_g.resize(w.d.n);
  w.m_over_dt.resize(w.d.n);
  for (std::size_t i = 0; i < w.d.n; ++i) {
    w.mu_g[i] = static_cast<float>(c.mu_bottom * w.d.weight[i]);
    w.m_over_dt[i] = static_cast<float>(w.d.mass[i] / c.dt);
  }
  w.dt = c.dt;
  set_rings(w, s, 0.0);
}

// Species pairs and species-wall (reported), species-bump (same reduced mass as the wall).
std::vector<ContactPair> species_pairs(const Config& c, bool bumps, bool present) {
  std::vector<ContactPair> out;
  auto key = [&](std::size_t k) {
    return "species[" + std::to_string(k) + "]." + (c.mass_model == MassModel::Weight ? "weight" : "diameter");
  };
  for (std::size_t a = 0; a < c.species.size(); ++a) {
    const double ma = mass_of(c, static_cast<int>(a), c.species[a].diameter / 2);
    for (std::size_t b = a; b < c.species.size(); ++b) {
      const double mb = mass_of(c, static_cast<int>(b), c.species[b].diameter / 2);
      const bool both = c.species[a].count > 0 && c.species[b].count > 0 && (a != b || c.species[a].count > 1);
      out.push_back({c.species[a].name + "-" + c.species[b].name, reduced(ma, mb), key(ma <= mb ? a : b), true,
                     present && both});
    }
    const bool any = present && c.species[a].count > 0 && c.walls_enabled;
    out.push_back({c.species[a].name + "-wall", ma, key(a), true, any});
    if (bumps) out.push_back({c.species[a].name + "-bump", ma, key(a), false, any});
  }
  return out;
}

}  // namespace scene_detail
}  // namespace shearcell
