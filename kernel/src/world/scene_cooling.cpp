#include "world/scene_cooling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <unordered_map>

#include "base/interrupt.hpp"
#include "base/number_text.hpp"

namespace shearcell {

namespace {

using namespace scene_detail;

// Attempts per disk before the placement gives up (a gas below kMaxPhi needs a few).
constexpr long kMaxAttempts = 1000000;

// Disk centres by cell of a square grid one largest diameter wide, for the overlap test of
// random placement: a new disk can overlap only disks of its own and the eight next cells. The
// cells are hashed, so memory grows with the disks, not with the rings' size.
class PlacementGrid {
 public:
  explicit PlacementGrid(double cell) : cell_(cell) {}
  bool free(const World& w, double x, double y, double r) const {
    const std::int64_t cx = index(x), cy = index(y);
    for (std::int64_t j = cy - 1; j <= cy + 1; ++j)
      for (std::int64_t i = cx - 1; i <= cx + 1; ++i) {
        const auto it = cells_.find(key(i, j));
        if (it == cells_.end()) continue;
        for (std::size_t k : it->second)
          if (std::hypot(w.d.x[k] - x, w.d.y[k] - y) < w.d.radius[k] + r) return false;
      }
    return true;
  }
  void add(std::size_t k, double x, double y) { cells_[key(index(x), index(y))].push_back(k); }

 private:
  std::int64_t index(double v) const { return static_cast<std::int64_t>(std::floor(v / cell_)); }
  static std::int64_t key(std::int64_t i, std::int64_t j) { return i * 4294967296LL + j; }
  double cell_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
};

}  // namespace

void CoolingScene::check(const Config& c) const {
  if (!c.walls_enabled) throw ConfigError("walls.enabled: the cooling scene holds its gas between the rings");
  double dmax = 0;
  for (const auto& sp : c.species) dmax = std::max(dmax, sp.diameter);
  const double gap = c.outer.radius - c.inner.radius - inner_bump_reach(c) - outer_bump_reach(c);
  if (gap < dmax)
    throw ConfigError("walls.outer.radius: the rings and their bumps leave " + number_text(gap) +
                      " m between them, less than the largest diameter (" + number_text(dmax) + " m)");
}

void CoolingScene::derive(Config& c) const {
  double area = 0;
  std::int64_t count = 0;
  for (const auto& s : c.species) {
    area += s.count * M_PI * s.diameter * s.diameter / 4;
    count += s.count;
  }
  if (count == 0) throw ConfigError("species: no disks (every count is 0)");
  if (static_cast<double>(count) >= kMaxDisks)
    throw ConfigError("species: " + std::to_string(count) + " disks in all, more than " + number_text(kMaxDisks));
  const double phi = area / (M_PI * (c.outer.radius * c.outer.radius - c.inner.radius * c.inner.radius));
  // what the placement fills: the annulus less the bumps' reach
  const double r0 = c.inner.radius + inner_bump_reach(c), r1 = c.outer.radius - outer_bump_reach(c);
  const double phi_free = area / (M_PI * (r1 * r1 - r0 * r0));
  if (phi_free > kMaxPhi)
    throw ConfigError("species: the disks would cover " + number_text(phi_free) + " of the annulus clear of the bumps, more than " +
                      number_text(kMaxPhi) + ": the cooling scene is a gas (for a dense packing use the couette scene)");
  c.inner.omega = c.outer.omega = 0;  // the rings rest (their omega keys are the shearing scenes')
  c.derived["n_disks"] = count;
  c.derived["phi_geometric"] = phi;
}

std::vector<ContactPair> CoolingScene::pairs(const Config& c) const {
  return species_pairs(c, c.inner.bump_radius > 0 || c.outer.bump_radius > 0, true);
}

// Two disks head-on at the initial speed (the centre-of-mass correction is of order 1/sqrt(N)).
double CoolingScene::impact_speed(const Config& c) const { return 2 * c.scene_number("cooling.speed"); }

Schedule CoolingScene::schedule(const Config& c) const {
  Schedule s;
  s.end = c.scene_number("cooling.time");
  s.phases = {{kCooling, 0.0, s.end}};
  s.measured = kCooling;
  s.extent = c.outer.radius + 4 * c.lattice_spacing;
  return s;
}

Schedule CoolingScene::build(World& w) const {
  const Config& c = w.cfg;
  std::mt19937_64 rng(c.seed);
  const std::vector<int> labels = shuffled_species(c, rng);
  double dmax = 0;
  for (const auto& sp : c.species) dmax = std::max(dmax, sp.diameter);
  PlacementGrid grid(dmax);
  w.d.resize(labels.size());
  const double speed = c.scene_number("cooling.speed");
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int sp = labels[i];
    const double a = c.species[sp].diameter / 2;
    const double r0 = c.inner.radius + inner_bump_reach(c) + a, r1 = c.outer.radius - outer_bump_reach(c) - a;
    // uniform in area between r0 and r1
    for (long attempt = 0;; ++attempt) {
      if (attempt == kMaxAttempts)
        throw ConfigError("species: no room for disk " + std::to_string(i) + " of " + std::to_string(labels.size()) +
                          " after " + std::to_string(kMaxAttempts) + " random positions; fewer disks or larger rings");
      if (attempt % 4096 == 0) check_interrupt("placing the gas");
      const double r = std::sqrt(r0 * r0 + uniform(rng()) * (r1 * r1 - r0 * r0)), th = 2 * M_PI * uniform(rng());
      const double x = r * std::cos(th), y = r * std::sin(th);
      if (!grid.free(w, x, y, a)) continue;
      w.d.x[i] = x;
      w.d.y[i] = y;
      w.d.radius[i] = a;
      grid.add(i, x, y);
      break;
    }
    const double ang = 2 * M_PI * uniform(rng());
    w.d.vx[i] = speed * std::cos(ang);
    w.d.vy[i] = speed * std::sin(ang);
    w.d.species[i] = sp;
    set_mass(w, i, mass_of(c, sp, a));
  }
  // The gas at rest as a whole: a drift would carry kinetic energy that collisions never cool.
  double m = 0, px = 0, py = 0;
  for (std::size_t i = 0; i < w.d.n; ++i) m += w.d.mass[i], px += w.d.mass[i] * w.d.vx[i], py += w.d.mass[i] * w.d.vy[i];
  for (std::size_t i = 0; i < w.d.n; ++i) w.d.vx[i] -= px / m, w.d.vy[i] -= py / m;
  const Schedule s = schedule(c);
  finish_world(w, s, c.outer.radius);
  return s;
}

// The rings rest throughout; their bumps are placed once, at t = 0.
void CoolingScene::set_boundaries(World& w, const Schedule&, double t) const {
  for (Ring* r : {&w.inner, &w.outer}) r->omega = 0, r->angle = 0, r->radial_speed = 0;
  place_moving_bumps(w, false, false, t);
}

}  // namespace shearcell
