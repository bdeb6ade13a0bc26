#include "io/config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "model/derived.hpp"
#include "io/json_reader.hpp"
#include "io/keys.hpp"
#include "numerics/integrators.hpp"
#include "run/scene.hpp"

namespace shearcell {

namespace {

std::string fmt(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

}  // namespace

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
  scene_of(c).check(c);
  c.law.k_t = c.alpha * c.law.k_n;
  if (const std::string why = tangential_check(c.laws, c.law); !why.empty()) throw ConfigError(why);
  if (const std::string why = tangential_check(preparation_laws(c), c.law); c.prep_tangential > 0 && !why.empty())
    fail("protocol.preparation_tangential_law", why);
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
}

Config parse_config(const nlohmann::json& j) {
  Config c;
  read_keys(j, c);
  check_relations(c);
  derive(c);
  c.resolved = keys_to_json(c);
  return c;
}

// The derived t_c, e_n, dt, and the checks of every contact pair the scene can form.
static void derive(Config& c) {
  const Scene& scene = scene_of(c);
  scene.derive(c);
  const double m00 = mass_of(c, 0, c.species[0].diameter / 2) / 2;  // two species-0 disks
  const double v = scene.impact_speed(c);  // a law whose t_c depends on the speed is judged at it
  const bool by_speed = speed_dependent(c.laws);
  if (by_speed && v == 0 && c.dt == 0)
    throw ConfigError("numerics.tc_over_dt: the elastic law's t_c depends on the impact speed, and nothing moves "
                      "at the start: give numerics.dt");
  const std::string damping_key = c.e_n_requested > 0 ? "contact.e_n" : "contact.gamma_n";
  if (c.e_n_requested > 0) c.law.gamma_n = gamma_for_restitution(c.laws, c.law, c.e_n_requested, m00, v);

  // Every pair must collide (not be overdamped); the reported ones get t_c and e_n.
  const std::vector<ContactPair> pairs = scene.pairs(c);
  nlohmann::json reported = nlohmann::json::object();
  for (const ContactPair& p : pairs) {
    const std::string key = p.report ? damping_key : p.key;
    if (const std::string why = collision_check(c.laws, c.law, p.m_eff); !why.empty())
      throw ConfigError(key + ": " + why + " for " + p.name + " (m_eff = " + fmt(p.m_eff) + " kg)");
    if (!p.report) continue;
    const Collision f = formula_collision(c.laws, c.law, p.m_eff, v);
    const Collision ex = exact_collision(c.laws, c.law, p.m_eff, v);
    if (!std::isfinite(ex.t_c))
      throw ConfigError(key + ": gamma_n = " + fmt(c.law.gamma_n) + " kg/s: a head-on collision of " + p.name +
                        " never separates");
    reported[p.name] = {{"m_eff", p.m_eff}, {"t_c", f.t_c}, {"e_n", f.e_n}, {"t_c_exact", ex.t_c}, {"e_n_exact", ex.e_n}};
  }
  if (by_speed) c.derived["impact_speed"] = v;

  // dt resolves the shortest contact there can be: the smallest t_c of the pairs the scene
  // can form with the disks present (the lightest pair of disks or of a disk and a wall,
  // whichever species is listed first), at least the integrator's floor of steps per contact.
  const ContactPair* shortest = nullptr;
  double tc = INFINITY;
  for (const ContactPair& p : pairs) {
    if (!p.sets_dt) continue;
    const double tp = formula_collision(c.laws, c.law, p.m_eff, v).t_c;
    if (tp < tc) tc = tp, shortest = &p;
  }
  std::string tc_pair = shortest ? shortest->name : "";
  if (!shortest) {  // a lone particle without walls: no contact, species 0's pair
    tc = formula_collision(c.laws, c.law, m00, v).t_c;
    tc_pair = c.species[0].name + "-" + c.species[0].name + " (no contact possible)";
  }
  const double floor = integrator_floor(c.integrator);
  const std::string integ = integrator_name(c.integrator);
  if (c.dt == 0) {
    if (c.tc_over_dt < floor)
      throw ConfigError("numerics.tc_over_dt: " + fmt(c.tc_over_dt) + " is below " + fmt(floor) +
                        ", the least t_c/dt the " + integ + " integrator resolves (docs/accuracy.md)");
    c.dt = tc / c.tc_over_dt;
  } else {
    c.tc_over_dt = tc / c.dt;
    if (c.tc_over_dt < floor)
      throw ConfigError("numerics.dt: t_c/dt = " + fmt(c.tc_over_dt) + " (t_c of " + tc_pair +
                        (shortest ? ", m_eff = " + fmt(shortest->m_eff) + " kg, its lighter mass set by " + shortest->key
                                  : std::string()) +
                        ") is below " + fmt(floor) + ", the least the " + integ + " integrator resolves; use dt <= " +
                        fmt(tc / floor) + (shortest ? " or a heavier disk" : ""));
  }
  if (c.snap_count > 0 && c.snap_interval < c.dt)
    throw ConfigError("output.snapshots.interval: " + fmt(c.snap_interval) +
                      " s is shorter than dt = " + fmt(c.dt) + " s");
  if (c.snap_count > 0 && c.snap_start + (c.snap_count - 1) * c.snap_interval > c.shear_time * (1 + 1e-12))
    throw ConfigError("output.snapshots: the last snapshot (" + fmt(c.snap_start + (c.snap_count - 1) * c.snap_interval) +
                      " s after the start of shear) is after the end of shear (" + fmt(c.shear_time) + " s)");
  if (c.observables_interval < c.dt)
    throw ConfigError("output.observables_interval: shorter than dt = " + fmt(c.dt) + " s");

  c.derived["pairs"] = reported;
  c.derived["gamma_n"] = c.law.gamma_n;
  if (c.e_n_requested > 0) c.derived["gamma_n_from_e_n"] = c.e_n_requested;
  // k_t is the spring's, the one tangential law with history (its elongation).
  c.derived["k_t"] = needs_history(c) ? c.law.k_t : 0.0;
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
