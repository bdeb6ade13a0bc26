#include "world/scene.hpp"

#include <algorithm>
#include <cmath>

#include "world/scenes.hpp"

namespace shearcell {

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
  return w.scene->build(w);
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

void move_rings(World& w, const Schedule& s, double t) {
  const Config& c = w.cfg;
  Ring& in = w.inner;
  Ring& out = w.outer;
  const bool was_moving_in = in.omega != 0 || in.radial_speed != 0;
  const bool was_moving_out = out.omega != 0 || out.radial_speed != 0;
  if (t < s.compression_end) {
    if (c.compression_steps == 1) {
      out.radius = s.fill_radius - c.compression_rate * t;
      out.radial_speed = -c.compression_rate;
    } else {
      // strokes of equal length, each followed by a rest of compression_pause but the last
      const double stroke = (s.fill_radius - c.outer.radius) / (c.compression_rate * c.compression_steps);
      const double cycle = stroke + c.compression_pause;
      const double k = std::min(std::floor(t / cycle), static_cast<double>(c.compression_steps - 1));
      const double in_stroke = std::min(t - k * cycle, stroke);
      out.radius = s.fill_radius - c.compression_rate * (k * stroke + in_stroke);
      out.radial_speed = t - k * cycle < stroke ? -c.compression_rate : 0.0;
    }
    in.omega = out.omega = 0;
    if (c.rotate_in_preparation) {
      in.omega = c.inner.omega;
      out.omega = c.outer.omega;
      in.angle = c.inner.omega * (t - s.shear_start);
      out.angle = c.outer.omega * (t - s.shear_start);
    }
  } else if (c.rotate_in_preparation) {
    out.radius = c.outer.radius;
    out.radial_speed = 0;
    in.omega = c.inner.omega;
    out.omega = c.outer.omega;
    in.angle = c.inner.omega * (t - s.shear_start);
    out.angle = c.outer.omega * (t - s.shear_start);
  } else {
    out.radius = c.outer.radius;
    out.radial_speed = 0;
    const bool shear = t >= s.shear_start;
    in.omega = shear ? c.inner.omega : 0;
    out.omega = shear ? c.outer.omega : 0;
    in.angle = shear ? c.inner.omega * (t - s.shear_start) : 0;
    out.angle = shear ? c.outer.omega * (t - s.shear_start) : 0;
  }
  // Bumps of a ring at rest stay where they are; a ring that just stopped is placed once.
  if (was_moving_in || in.omega != 0 || t == 0) w.b.place(in, 0);
  if (was_moving_out || out.omega != 0 || out.radial_speed != 0 || t == 0) w.b.place(out, 1);
}

void finish_world(World& w, const Schedule& s) {
  const Config& c = w.cfg;
  w.inner = make_ring(c.inner, true, c.inner.radius);
  w.outer = make_ring(c.outer, false, s.fill_radius);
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
