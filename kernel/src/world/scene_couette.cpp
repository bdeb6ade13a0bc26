#include "world/scene_couette.hpp"

#include "base/number_text.hpp"
#include "base/interrupt.hpp"
#include "model/table_ii.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>

namespace shearcell {

namespace {

using namespace scene_detail;

constexpr double kPaperPhi = table_ii::kPaperPhi;
// Table II's disk area over its annulus: the geometric phi the paper calls kPaperPhi.
double table_ii_phi() {
  using namespace table_ii;
  double area = 0;
  for (const SpeciesRow& s : kSpecies) area += s.count * M_PI * s.diameter * s.diameter / 4;
  return area / (M_PI * (kOuterRadius * kOuterRadius - kInnerRadius * kInnerRadius));
}
const double kTableIIPhi = table_ii_phi();

// Every site (x, y) of the triangular lattice of spacing a with rmin <= r <= rmax, row by row.
template <class Visit>
void for_each_lattice_site(double a, double rmin, double rmax, Visit&& visit) {
  const double h = a * std::sqrt(3.0) / 2;
  const int rows = static_cast<int>(std::ceil(rmax / h)) + 1;
  for (int row = -rows; row <= rows; ++row) {
    const double y = row * h, shift = (row & 1) ? a / 2 : 0.0;
    const int cols = static_cast<int>(std::ceil(rmax / a)) + 1;
    for (int col = -cols; col <= cols; ++col) {
      const double x = col * a + shift, r = std::hypot(x, y);
      if (r >= rmin && r <= rmax) visit(x, y);
    }
  }
}

std::vector<std::pair<double, double>> lattice_in_annulus(double a, double rmin, double rmax) {
  std::vector<std::pair<double, double>> pts;
  for_each_lattice_site(a, rmin, rmax, [&](double x, double y) { pts.emplace_back(x, y); });
  // Innermost first, so the N disks fill the annulus from the inner ring outward.
  std::stable_sort(pts.begin(), pts.end(), [](const auto& p, const auto& q) {
    return p.first * p.first + p.second * p.second < q.first * q.first + q.second * q.second;
  });
  return pts;
}

// The number of sites lattice_in_annulus lists, without listing them (validate's schedule of a
// large cell must not hold its lattice in memory).
std::size_t lattice_count(double a, double rmin, double rmax) {
  std::size_t n = 0;
  for_each_lattice_site(a, rmin, rmax, [&](double, double) { ++n; });
  return n;
}

// More triangular-lattice sites than an annulus of these radii can hold (its area per site
// plus a site per spacing along both rims): a radius below this count cannot fit the disks.
double sites_at_most(double a, double rmin, double rmax) {
  if (rmax <= rmin) return 0;
  return M_PI * (rmax * rmax - rmin * rmin) / (a * a * std::sqrt(3.0) / 2) + 2 * M_PI * (rmax + rmin) / a * 2 + 16;
}

// The enlarged annulus: grown from the outer ring by a quarter spacing until every disk has a
// lattice site clear of the outer bumps. Radii that cannot hold the disks by area are passed
// without listing their sites, so the work is that of the last few radii.
constexpr double kMaxLatticeWalk = 1.0e9;

struct Fill {
  double radius;
  std::vector<std::pair<double, double>> sites;  // innermost first
};

Fill fill_of(const Config& c, std::size_t n, bool keep_sites) {
  const double a = c.lattice_spacing;
  const double rmin = c.inner.radius + c.inner.bump_offset + c.inner.bump_radius + a / 2;
  const double outer_margin = -c.outer.bump_offset + c.outer.bump_radius + a / 2;
  Fill f{c.outer.radius, {}};
  for (long grown = 0;; ++grown) {
    if (grown > 10000000)
      throw ConfigError("fill.lattice_spacing: the lattice fill of " + std::to_string(n) +
                        " disks does not fit within ten million quarter-spacings of walls.outer.radius");
    const double rmax = f.radius - outer_margin;
    // the square of lattice points the listing walks, bounded (and its row counts fit an int)
    const double walked = (2 * std::ceil(rmax / (a * std::sqrt(3.0) / 2)) + 3) * (2 * std::ceil(rmax / a) + 3);
    if (!(walked <= kMaxLatticeWalk))
      throw ConfigError("walls.outer.radius: the lattice fill (spacing fill.lattice_spacing = " + number_text(a) + " m) would walk " +
                        number_text(walked) + " lattice points of a square " + number_text(2 * rmax) + " m across, more than " +
                        number_text(kMaxLatticeWalk));
    if (sites_at_most(a, rmin, rmax) >= static_cast<double>(n)) {
      check_interrupt("filling the lattice");
      if (!keep_sites) {
        if (lattice_count(a, rmin, rmax) >= n) break;
      } else {
        f.sites = lattice_in_annulus(a, rmin, rmax);
        if (f.sites.size() >= n) break;
      }
    }
    f.radius += a / 4;
  }
  if (keep_sites) f.sites.resize(n);
  return f;
}

Schedule schedule_of(const Config& c, double fill_radius) {
  Schedule s;
  const double compression_end =
      (fill_radius - c.outer.radius) / c.compression_rate + (c.compression_steps - 1) * c.compression_pause;
  const double shear_start = compression_end + c.relax_time;
  s.end = shear_start + c.shear_time;
  s.phases = {{CouetteScene::kCompression, 0.0, compression_end},
              {CouetteScene::kRelaxation, compression_end, shear_start},
              {kShear, shear_start, s.end}};
  s.extent = fill_radius + 4 * c.lattice_spacing;
  return s;
}

// The outer ring at time t of the compression: from its radius at t = 0 in at
// protocol.compression_rate, in protocol.compression_steps strokes of equal length, each
// followed by a rest of protocol.compression_pause but the last.
void compress_outer_ring(World& w, double t) {
  const Config& c = w.cfg;
  Ring& out = w.outer;
  const double from = out.start_radius;
  if (c.compression_steps == 1) {
    out.radius = from - c.compression_rate * t;
    out.radial_speed = -c.compression_rate;
  } else {
    const double stroke = (from - c.outer.radius) / (c.compression_rate * c.compression_steps);
    const double cycle = stroke + c.compression_pause;
    const double k = std::min(std::floor(t / cycle), static_cast<double>(c.compression_steps - 1));
    const double in_stroke = std::min(t - k * cycle, stroke);
    out.radius = from - c.compression_rate * (k * stroke + in_stroke);
    out.radial_speed = t - k * cycle < stroke ? -c.compression_rate : 0.0;
  }
}

std::size_t disk_count(const Config& c) {
  std::size_t n = 0;
  for (const auto& sp : c.species) n += static_cast<std::size_t>(sp.count);
  return n;
}

}  // namespace

void CouetteScene::check(const Config& c) const {
  if (!c.walls_enabled) throw ConfigError("walls.enabled: the couette scene needs its rings");
  // the rings' bumps must leave room for a disk between them
  double dmax = 0;
  for (const auto& sp : c.species) dmax = std::max(dmax, sp.diameter);
  const double inner_reach = inner_bump_reach(c), outer_reach = outer_bump_reach(c);
  const double gap = c.outer.radius - c.inner.radius - inner_reach - outer_reach;
  if (gap < dmax)
    throw ConfigError(std::string(inner_reach >= outer_reach ? "walls.inner.bump_radius" : "walls.outer.bump_radius") +
                      ": the bumps leave " + number_text(gap) + " m between the rings, less than the largest diameter (" +
                      number_text(dmax) + " m)");
}

void CouetteScene::derive(Config& c) const {
  resolve_shear_time(c);
  const double annulus = M_PI * (c.outer.radius * c.outer.radius - c.inner.radius * c.inner.radius);
  double area = 0;
  std::int64_t count = 0;
  for (const auto& s : c.species) {
    area += s.count * M_PI * s.diameter * s.diameter / 4;
    count += s.count;
  }
  if (c.phi > 0) {
    if (count == 0) throw ConfigError("species: counts are all 0, so phi has no species ratio");
    // The paper's phi is proportional to the count: 2911 disks of Table II <-> 0.811.
    const double target = c.phi_definition == "paper" ? c.phi * kTableIIPhi / kPaperPhi : c.phi;
    const double scale = target * annulus / area;
    for (std::size_t k = 0; k < c.species.size(); ++k) {
      const double want = c.species[k].count * scale;
      if (!(want < kMaxDisks))
        throw ConfigError("fill.phi: " + number_text(c.phi) + " would need " + number_text(want) + " disks of species[" +
                          std::to_string(k) + "] (diameter " + number_text(c.species[k].diameter) + " m) between the rings, more than " +
                          number_text(kMaxDisks));
    }
    for (auto& s : c.species) s.count = static_cast<int>(std::lround(s.count * scale));
    area = 0;
    count = 0;
    for (const auto& s : c.species) {
      area += s.count * M_PI * s.diameter * s.diameter / 4;
      count += s.count;
    }
    if (count == 0)
      throw ConfigError("fill.phi: " + number_text(c.phi) + " leaves no disks (every species count rounds to 0)");
    c.derived["phi_requested"] = c.phi;
  }
  const double phi_geom = area / annulus;
  if (phi_geom > 0.9)
    throw ConfigError("species: the disks would cover " + number_text(phi_geom) +
                      " of the annulus (> 0.9): more disks than fit between the rings");
  if (count == 0) throw ConfigError("species: no disks (every count is 0)");
  if (static_cast<double>(count) >= kMaxDisks)
    throw ConfigError("species: " + std::to_string(count) + " disks in all, more than " + number_text(kMaxDisks));
  c.derived["phi_geometric"] = phi_geom;
  c.derived["phi_paper"] = phi_geom * kPaperPhi / kTableIIPhi;
  c.derived["n_disks"] = count;
}

std::vector<ContactPair> CouetteScene::pairs(const Config& c) const {
  return species_pairs(c, c.inner.bump_radius > 0 || c.outer.bump_radius > 0, true);
}

// Two disks at the initial speed head-on, or one against the outer ring moving in or a
// turning ring's surface.
double CouetteScene::impact_speed(const Config& c) const {
  const double wall = std::max({c.compression_rate, std::abs(c.inner.omega) * c.inner.radius,
                                std::abs(c.outer.omega) * c.outer.radius});
  return std::max(2 * c.initial_speed, c.initial_speed + wall);
}

Schedule CouetteScene::build(World& w) const {
  const Config& c = w.cfg;
  Schedule s;
  std::mt19937_64 rng(c.seed);
  const std::vector<int> labels = shuffled_species(c, rng);
  const double a = c.lattice_spacing;
  Fill fill = fill_of(c, labels.size(), true);
  const double rfill = fill.radius;
  std::vector<std::pair<double, double>>& pts = fill.sites;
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
    const double ang = 2 * M_PI * uniform(rng());
    w.d.vx[i] = c.initial_speed * std::cos(ang);
    w.d.vy[i] = c.initial_speed * std::sin(ang);
    w.d.radius[i] = c.species[sp].diameter / 2;
    w.d.species[i] = sp;
    set_mass(w, i, mass_of(c, sp, w.d.radius[i]));
  }
  s = schedule_of(c, rfill);
  finish_world(w, s, rfill);
  return s;
}

Schedule CouetteScene::schedule(const Config& c) const { return schedule_of(c, fill_radius(c)); }

// Compression: the outer ring moves in, both rest (or turn, with protocol.rotate_in_preparation,
// as from the start of shear); then the outer ring stays at walls.outer.radius and both turn
// from the start of shear.
void CouetteScene::set_boundaries(World& w, const Schedule& s, double t) const {
  const double shear_start = s.start_of(kShear);
  if (t >= s.phase(kCompression).end) {
    rotate_rings(w, shear_start, t);
    return;
  }
  const bool was_moving_in = ring_moving(w.inner), was_moving_out = ring_moving(w.outer);
  compress_outer_ring(w, t);
  turn_rings(w, shear_start, t);
  place_moving_bumps(w, was_moving_in, was_moving_out, t);
}

double CouetteScene::fill_radius(const Config& c) const { return fill_of(c, disk_count(c), false).radius; }

}  // namespace shearcell
