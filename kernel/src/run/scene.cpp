#include "run/scene.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <random>

namespace shearcell {

namespace {

// Portable uniform in [0, 1): std::uniform_real_distribution is not specified bit for bit.
double uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

void set_mass(World& w, std::size_t i, double mass) {
  Disks& d = w.d;
  d.mass[i] = mass;
  d.inv_mass[i] = 1.0 / mass;
  d.inv_inertia[i] = 2.0 / (mass * d.radius[i] * d.radius[i]);  // flat disk: I = m a^2 / 2
  d.weight[i] = mass * w.cfg.gravity;
}

std::vector<std::pair<double, double>> lattice_in_annulus(double a, double rmin, double rmax) {
  std::vector<std::pair<double, double>> pts;
  const double h = a * std::sqrt(3.0) / 2;
  const int rows = static_cast<int>(std::ceil(rmax / h)) + 1;
  for (int row = -rows; row <= rows; ++row) {
    const double y = row * h, shift = (row & 1) ? a / 2 : 0.0;
    const int cols = static_cast<int>(std::ceil(rmax / a)) + 1;
    for (int col = -cols; col <= cols; ++col) {
      const double x = col * a + shift, r = std::hypot(x, y);
      if (r >= rmin && r <= rmax) pts.emplace_back(x, y);
    }
  }
  // Innermost first, so the N disks fill the annulus from the inner ring outward.
  std::stable_sort(pts.begin(), pts.end(), [](const auto& p, const auto& q) {
    return p.first * p.first + p.second * p.second < q.first * q.first + q.second * q.second;
  });
  return pts;
}

}  // namespace

Schedule build_scene(World& w) {
  const Config& c = w.cfg;
  Schedule s;
  std::mt19937_64 rng(c.seed);
  if (c.scene == Scene::Particles) {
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
      set_mass(w, i, p.mass > 0 ? p.mass : mass_of(c, p.species, p.radius));
    }
    s.fill_radius = c.outer.radius;
    s.compression_end = s.shear_start = 0;
  } else {
    std::vector<int> labels;
    for (std::size_t k = 0; k < c.species.size(); ++k) labels.insert(labels.end(), c.species[k].count, static_cast<int>(k));
    for (std::size_t i = labels.size(); i > 1; --i) {  // Fisher-Yates with the portable uniform
      const auto j = static_cast<std::size_t>(uniform(rng) * static_cast<double>(i));
      std::swap(labels[i - 1], labels[std::min(j, i - 1)]);
    }
    const double a = c.lattice_spacing;
    const double rmin = c.inner.radius + c.inner.bump_offset + c.inner.bump_radius + a / 2;
    // Enlarge the annulus until every disk has a lattice site clear of the outer bumps.
    const double outer_margin = -c.outer.bump_offset + c.outer.bump_radius + a / 2;
    double rfill = c.outer.radius;
    std::vector<std::pair<double, double>> pts;
    for (;;) {
      pts = lattice_in_annulus(a, rmin, rfill - outer_margin);
      if (pts.size() >= labels.size()) break;
      rfill += a / 4;
    }
    pts.resize(labels.size());
    // Number the disks along a Morton curve: neighbours in space get nearby indices, so the
    // force loop finds a disk's partners in cache (radius order made that 2x slower).
    auto morton = [&](const std::pair<double, double>& p) {
      const auto cx = static_cast<std::uint32_t>((p.first + rfill) / a), cy = static_cast<std::uint32_t>((p.second + rfill) / a);
      std::uint64_t key = 0;
      for (int b = 0; b < 16; ++b) key |= ((std::uint64_t(cx) >> b & 1) << (2 * b)) | ((std::uint64_t(cy) >> b & 1) << (2 * b + 1));
      return key;
    };
    std::stable_sort(pts.begin(), pts.end(), [&](const auto& p, const auto& q) { return morton(p) < morton(q); });
    w.d.resize(labels.size());
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const int sp = labels[i];
      w.d.x[i] = pts[i].first;
      w.d.y[i] = pts[i].second;
      const double ang = 2 * M_PI * uniform(rng);
      w.d.vx[i] = c.initial_speed * std::cos(ang);
      w.d.vy[i] = c.initial_speed * std::sin(ang);
      w.d.radius[i] = c.species[sp].diameter / 2;
      w.d.species[i] = sp;
      set_mass(w, i, mass_of(c, sp, w.d.radius[i]));
    }
    s.fill_radius = rfill;
    s.compression_end = (rfill - c.outer.radius) / c.compression_rate;
    s.shear_start = s.compression_end + c.relax_time;
  }
  s.end = s.shear_start + c.shear_time;
  w.inner = make_ring(c.inner, true, c.inner.radius);
  w.outer = make_ring(c.outer, false, s.fill_radius);
  if (!c.walls_enabled) {
    w.inner.bump_angle0.clear();
    w.outer.bump_angle0.clear();
  }
  w.b.init(w.inner, w.outer);
  w.min_radius = *std::min_element(w.d.radius.begin(), w.d.radius.end());
  w.pairs.resize(w.d.n);
  w.mu_g.resize(w.d.n);
  w.m_over_dt.resize(w.d.n);
  for (std::size_t i = 0; i < w.d.n; ++i) {
    w.mu_g[i] = static_cast<float>(c.mu_bottom * w.d.weight[i]);
    w.m_over_dt[i] = static_cast<float>(w.d.mass[i] / c.dt);
  }
  w.dt = c.dt;
  set_rings(w, s, 0.0);
  return s;
}

void set_rings(World& w, const Schedule& s, double t) {
  const Config& c = w.cfg;
  Ring& in = w.inner;
  Ring& out = w.outer;
  const bool was_moving_in = in.omega != 0 || in.radial_speed != 0;
  const bool was_moving_out = out.omega != 0 || out.radial_speed != 0;
  if (t < s.compression_end) {
    out.radius = s.fill_radius - c.compression_rate * t;
    out.radial_speed = -c.compression_rate;
    in.omega = out.omega = 0;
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

}  // namespace shearcell
