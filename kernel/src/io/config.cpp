#include "io/config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "model/derived.hpp"
#include "io/json_reader.hpp"
#include "io/keys.hpp"

namespace shearcell {

namespace {

constexpr double kPaperPhi = 0.811;  // the paper's phi for Table II's 2511 + 400 disks

std::string fmt(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

}  // namespace

double small_diameter(const Config& c) { return c.species.front().diameter; }

double mass_of(const Config& c, int species, double radius) {
  if (c.mass_model == MassModel::Weight) return c.species.at(species).weight / c.gravity;
  return c.density * c.height * M_PI * radius * radius;
}

static void derive(Config& c);

// Checks that need several keys at once; each names the key it concerns.
static void check_relations(Config& c) {
  auto fail = [](const std::string& key, const std::string& why) { throw ConfigError(key + ": " + why); };
  for (const auto& [name, r] : {std::pair<const char*, const RingConfig&>{"walls.inner", c.inner}, {"walls.outer", c.outer}}) {
    if (r.bump_radius > 0 && r.bump_spacing < 1e-9) fail(std::string(name) + ".bump_spacing", "too small");
    if (std::abs(r.bump_offset) > r.bump_radius)
      fail(std::string(name) + ".bump_offset", "must lie within +-bump_radius, got " + fmt(r.bump_offset));
  }
  if (c.outer.radius <= c.inner.radius)
    fail("walls.outer.radius", "must exceed inner.radius (" + fmt(c.inner.radius) + ")");
  if (c.scene == Scene::Couette && !c.walls_enabled) fail("walls.enabled", "the couette scene needs its rings");
  if (c.tangential_law == TangentialLaw::Spring && !(c.alpha > 0))
    fail("contact.alpha", "must be > 0 with tangential_law \"spring\" (k_t = alpha k_n)");
  c.law.k_t = c.alpha * c.law.k_n;
  double dmax = 0;
  for (const auto& s : c.species) dmax = std::max(dmax, s.diameter);
  if (c.lattice_spacing < dmax * (1 - 1e-12))
    fail("fill.lattice_spacing",
         "must be >= the largest diameter (" + fmt(dmax) + " m), or the lattice starts with overlaps");
  const double w = std::max(std::abs(c.inner.omega), std::abs(c.outer.omega));
  if (c.shear_time == 0) {
    if (w == 0) fail("protocol.shear_time", "missing value: no ring rotates, so revolutions are undefined");
    c.shear_time = c.shear_revolutions * 2 * M_PI / w;
  } else {
    c.shear_revolutions = w > 0 ? c.shear_time * w / (2 * M_PI) : 0;
  }
  if (c.near_skin > c.skin)
    fail("numerics.near_skin", "must be at most numerics.skin (" + fmt(c.skin) + " m), got " + fmt(c.near_skin) +
                                   ": the near list is selected from the table");
  for (std::size_t i = 0; i < c.particles.size(); ++i)
    if (c.particles[i].species >= static_cast<int>(c.species.size()))
      fail("particles[" + std::to_string(i) + "].species", "no such species");
}

Config parse_config(const nlohmann::json& j) {
  Config c;
  read_keys(j, c);
  check_relations(c);
  derive(c);
  c.resolved = keys_to_json(c);
  return c;
}

// Checks that need several keys at once, and the derived t_c, e_n, dt.
static void derive(Config& c) {
  const double m0 = mass_of(c, 0, c.species[0].diameter / 2);
  const double m00 = m0 / 2;  // two species-0 disks
  if (c.e_n_requested > 0) c.law.gamma_n = gamma_for_restitution(c.law.k_n, c.e_n_requested, m00);
  nlohmann::json pairs = nlohmann::json::object();
  // dt resolves the shortest contact there can be: the smallest t_c of any pair of disks or of
  // a disk and a wall (the lightest pair; species 0's pair only when species 0 is lightest).
  double tc = INFINITY;
  std::string tc_pair;
  bool sets_dt = c.scene == Scene::Couette;  // a particles scene: its particles' pairs set dt
  auto contact_time = [&](const std::string& name, double meff) {
    if (c.law.gamma_n >= critical_damping(c.law.k_n, meff))
      throw ConfigError(std::string(c.e_n_requested > 0 ? "contact.e_n" : "contact.gamma_n") +
                        ": gamma_n = " + fmt(c.law.gamma_n) + " kg/s is at or above critical damping (" +
                        fmt(critical_damping(c.law.k_n, meff)) + ") for " + name +
                        ": the paper's t_c = pi / omega has no real omega there, and dt derives from it");
    const Collision lin = linear_oscillator(c.law.k_n, c.law.gamma_n, meff);
    if (sets_dt && lin.t_c < tc) tc = lin.t_c, tc_pair = name;
    return lin;
  };
  auto report = [&](const std::string& name, double meff) {
    const Collision lin = contact_time(name, meff);
    const Collision ex = head_on(c.normal_law, c.law.k_n, c.law.gamma_n, meff);
    pairs[name] = {{"m_eff", meff}, {"t_c", lin.t_c}, {"e_n", lin.e_n},
                   {"t_c_exact", ex.t_c}, {"e_n_exact", ex.e_n}};
  };
  // Couette: every pair of species present and each with the walls. Particles: the pairs of
  // its particles (explicit masses may be lighter than their species'), the walls if enabled.
  for (size_t a = 0; a < c.species.size(); ++a) {
    const double ma = mass_of(c, static_cast<int>(a), c.species[a].diameter / 2);
    for (size_t b = a; b < c.species.size(); ++b) {
      const double mb = mass_of(c, static_cast<int>(b), c.species[b].diameter / 2);
      sets_dt = c.scene == Scene::Couette && c.species[a].count > 0 && c.species[b].count > 0 &&
                (a != b || c.species[a].count > 1);
      report(c.species[a].name + "-" + c.species[b].name, ma * mb / (ma + mb));
    }
    sets_dt = c.scene == Scene::Couette && c.species[a].count > 0;
    report(c.species[a].name + "-wall", ma);
  }
  sets_dt = true;
  if (c.scene == Scene::Particles) {
    std::vector<double> m;
    for (const auto& p : c.particles) m.push_back(p.mass > 0 ? p.mass : mass_of(c, p.species, p.radius));
    std::sort(m.begin(), m.end());
    if (m.size() >= 2) contact_time("the two lightest particles", m[0] * m[1] / (m[0] + m[1]));
    if (!m.empty() && c.walls_enabled) contact_time("the lightest particle and a wall", m[0]);
  }
  if (!std::isfinite(tc)) {  // a lone particle without walls: no contact, species 0's pair
    tc = linear_oscillator(c.law.k_n, c.law.gamma_n, m00).t_c;
    tc_pair = c.species[0].name + "-" + c.species[0].name + " (no contact possible)";
  }
  // The least t_c/dt each integrator resolves (docs/accuracy.md, "The extremes"): below it a
  // head-on collision's e_n is off by more than 15% at some contact phase, and the test cells
  // go unstable below 6 (Verlet), 4 (Euler) and 20 (Gear, whose stability interval is about a
  // third of Verlet's).
  const double floor = c.integrator == Integrator::Gear ? 20 : 10;
  const char* integ = c.integrator == Integrator::Gear ? "gear" : c.integrator == Integrator::Euler ? "euler" : "verlet";
  if (c.dt == 0) {
    if (c.tc_over_dt < floor)
      throw ConfigError("numerics.tc_over_dt: " + fmt(c.tc_over_dt) + " is below " + fmt(floor) +
                        ", the least t_c/dt the " + integ + " integrator resolves (docs/accuracy.md)");
    c.dt = tc / c.tc_over_dt;
  } else {
    c.tc_over_dt = tc / c.dt;
    if (c.tc_over_dt < floor)
      throw ConfigError("numerics.dt: t_c/dt = " + fmt(c.tc_over_dt) + " (t_c of " + tc_pair + ") is below " +
                        fmt(floor) + ", the least the " + integ + " integrator resolves; use dt <= " + fmt(tc / floor));
  }
  if (c.snap_count > 0 && c.snap_interval < c.dt)
    throw ConfigError("output.snapshots.interval: " + fmt(c.snap_interval) +
                      " s is shorter than dt = " + fmt(c.dt) + " s");
  if (c.snap_count > 0 && c.snap_start + (c.snap_count - 1) * c.snap_interval > c.shear_time * (1 + 1e-12))
    throw ConfigError("output.snapshots: the last snapshot (" + fmt(c.snap_start + (c.snap_count - 1) * c.snap_interval) +
                      " s after the start of shear) is after the end of shear (" + fmt(c.shear_time) + " s)");
  if (c.observables_interval < c.dt)
    throw ConfigError("output.observables_interval: shorter than dt = " + fmt(c.dt) + " s");

  if (c.scene == Scene::Couette) {
    const double annulus = M_PI * (c.outer.radius * c.outer.radius - c.inner.radius * c.inner.radius);
    double area = 0, count = 0;
    for (const auto& s : c.species) {
      area += s.count * M_PI * s.diameter * s.diameter / 4;
      count += s.count;
    }
    if (c.phi > 0) {
      if (count == 0) throw ConfigError("species: counts are all 0, so phi has no species ratio");
      double target = c.phi;
      if (c.phi_definition == "paper") {
        // Paper's phi is proportional to the count: 2911 disks of Table II <-> 0.811.
        const double ref_area = 2511 * M_PI * 7.42e-3 * 7.42e-3 / 4 + 400 * M_PI * 8.99e-3 * 8.99e-3 / 4;
        const double ref_annulus = M_PI * (0.2524 * 0.2524 - 0.1032 * 0.1032);
        target = c.phi * (ref_area / ref_annulus) / kPaperPhi;
      }
      const double scale = target * annulus / area;
      for (auto& s : c.species) s.count = static_cast<int>(std::lround(s.count * scale));
      area = 0;
      for (const auto& s : c.species) area += s.count * M_PI * s.diameter * s.diameter / 4;
    }
    if (c.phi > 0) c.derived["phi_requested"] = c.phi;
    const double phi_geom = area / annulus;
    if (phi_geom > 0.9)
      throw ConfigError("species: the disks would cover " + fmt(phi_geom) +
                        " of the annulus (> 0.9): more disks than fit between the rings");
    if (count == 0 && c.phi < 0) throw ConfigError("species: no disks (every count is 0)");
    c.derived["phi_geometric"] = phi_geom;
    c.derived["phi_paper"] = phi_geom * kPaperPhi /
        ((2511 * M_PI * 7.42e-3 * 7.42e-3 / 4 + 400 * M_PI * 8.99e-3 * 8.99e-3 / 4) /
         (M_PI * (0.2524 * 0.2524 - 0.1032 * 0.1032)));
    int n = 0;
    for (const auto& s : c.species) n += s.count;
    c.derived["n_disks"] = n;
  } else {
    c.derived["n_disks"] = c.particles.size();
  }
  c.derived["pairs"] = pairs;
  c.derived["gamma_n"] = c.law.gamma_n;
  if (c.e_n_requested > 0) c.derived["gamma_n_from_e_n"] = c.e_n_requested;
  c.derived["k_t"] = c.tangential_law == TangentialLaw::Spring ? c.law.k_t : 0.0;
  c.derived["dt"] = c.dt;
  c.derived["tc_over_dt"] = c.tc_over_dt;
  c.derived["tc_over_dt_pair"] = tc_pair;
  c.derived["shear_time"] = c.shear_time;
}

Config load_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(path + ": not valid JSON: " + e.what());
  }
  return parse_config(j);
}

}  // namespace shearcell
