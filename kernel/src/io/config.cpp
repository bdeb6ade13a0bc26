#include "io/config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "model/derived.hpp"
#include "io/json_reader.hpp"
#include "io/keys.hpp"
#include "numerics/integrators.hpp"
#include "base/number_text.hpp"
#include "world/scene.hpp"

namespace shearcell {

namespace {

constexpr double kMaxBumps = 1.0e7;      // per ring
// Steps a run may take: step * dt is then exact to the last bit of the time (2^53).
constexpr double kMaxSteps = 9007199254740992.0;
// Cells of the neighbour grid: two int32 arrays of this length (~1 GiB).
constexpr double kMaxGridCells = 134217728.0;  // 2^27

// The step count, the snapshot buffer and the neighbour grid a run will need, from its
// schedule: each a number the kernel stores as an integer, refused here (naming the keys it
// comes from) rather than overflowing in the time loop.
void check_run_size(Config& c, const Schedule& s) {
  const double steps = std::ceil(s.end / c.dt);
  if (!(steps <= kMaxSteps))
    throw ConfigError("numerics.dt: the run lasts " + number_text(s.end) + " s (protocol.* and the fill) and dt = " + number_text(c.dt) +
                      " s (from contact.k_n, the masses and numerics.tc_over_dt, or given): " + number_text(steps) +
                      " steps, more than 2^53; make dt larger or the run shorter");
  double n = 0, rmax = 0;
  for (const auto& sp : c.species) rmax = std::max(rmax, sp.diameter / 2);
  for (const auto& p : c.particles) rmax = std::max(rmax, p.radius);
  rmax = std::max({rmax, c.inner.bump_radius, c.outer.bump_radius});
  n = c.derived.value("n_disks", 0.0);
  // positions, velocities, spins: five doubles per disk and snapshot, held until the file is written
  const double bytes = 40.0 * n * c.snap_count;
  if (!(bytes <= std::ldexp(1.0, 48)))
    throw ConfigError("output.snapshots.count: " + std::to_string(c.snap_count) + " snapshots of " + number_text(n) +
                      " disks would take " + number_text(bytes / std::ldexp(1.0, 30)) + " GiB");
  const double cells = std::pow(std::ceil(2 * s.extent / (2 * rmax + c.skin)), 2);
  if (!(cells <= kMaxGridCells))
    throw ConfigError(std::string(c.particles.empty() ? "walls.outer.radius" : "particles[].position") +
                      ": the region the disks can reach is " + number_text(2 * s.extent) + " m across, " + number_text(cells) +
                      " neighbour cells of " + number_text(2 * rmax + c.skin) + " m, more than " + number_text(kMaxGridCells));
  if (c.snap_count > 0) {
    const Phase& m = s.phase(s.measured);
    const double last = c.snap_start + (c.snap_count - 1) * c.snap_interval;
    if (last > (m.end - m.start) * (1 + 1e-12))
      throw ConfigError("output.snapshots: the last snapshot (" + number_text(last) + " s after the start of " + m.name +
                        ") is after the end of " + m.name + " (" + number_text(m.end - m.start) + " s)");
  }
  c.derived["steps"] = static_cast<std::int64_t>(steps);
  c.derived["measured_phase"] = s.measured;
  c.derived["measured_start"] = s.measured_start();
}

}  // namespace


static void derive(Config& c);

// Checks that need several keys at once; each names the key it concerns.
static void check_relations(Config& c) {
  auto fail = [](const std::string& key, const std::string& why) { throw ConfigError(key + ": " + why); };
  for (const auto& [name, r] : {std::pair<const char*, const RingConfig&>{"walls.inner", c.inner}, {"walls.outer", c.outer}}) {
    if (r.bump_radius > 0 && r.bump_spacing < 1e-9) fail(std::string(name) + ".bump_spacing", "too small");
    // as many bumps as the spacing fits around the ring (model/walls.cpp), at most kMaxBumps
    const double bumps = 2 * M_PI * (r.radius + r.bump_offset) / r.bump_spacing;
    if (r.bump_radius > 0 && !(bumps <= kMaxBumps))
      fail(std::string(name) + ".bump_spacing", number_text(r.bump_spacing) + " m puts " + number_text(bumps) + " bumps on the ring, more than " +
                                                   number_text(kMaxBumps));
    if (std::abs(r.bump_offset) > r.bump_radius)
      fail(std::string(name) + ".bump_offset", "must lie within +-bump_radius, got " + number_text(r.bump_offset));
  }
  if (c.outer.radius <= c.inner.radius)
    fail("walls.outer.radius", "must exceed inner.radius (" + number_text(c.inner.radius) + ")");
  scene_of(c).check(c);
  resolve_law_params(c.contact);
  if (const std::string why = tangential_check(c.laws, c.contact); !why.empty()) throw ConfigError(why);
  if (const std::string why = tangential_check(preparation_laws(c), c.contact); c.prep_tangential > 0 && !why.empty())
    fail("protocol.preparation_tangential_law", why);
  double dmax = 0;
  for (const auto& s : c.species) dmax = std::max(dmax, s.diameter);
  if (c.lattice_spacing < dmax * (1 - 1e-12))
    fail("fill.lattice_spacing",
         "must be >= the largest diameter (" + number_text(dmax) + " m), or the lattice starts with overlaps");
  if (c.near_skin > c.skin)
    fail("numerics.near_skin", "must be at most numerics.skin (" + number_text(c.skin) + " m), got " + number_text(c.near_skin) +
                                   ": the near list is selected from the table");
}

// Equal JSON, numbers to 1e-12 relative: a resolved config gives dt where the original gave
// tc_over_dt, so a value derived back from dt may differ in its last bit.
static bool about_equal(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    return x == y || std::abs(x - y) <= 1e-12 * std::max(std::abs(x), std::abs(y));
  }
  if (a.type() != b.type() || a.size() != b.size()) return false;
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!b.contains(it.key()) || !about_equal(*it, b.at(it.key()))) return false;
    return true;
  }
  if (a.is_array()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!about_equal(a[i], b[i])) return false;
    return true;
  }
  return a == b;
}

// A config may carry the `derived` object `validate` prints beside the resolved keys (so that
// its output is a config again); what it shares with this config's derived values must agree.
// (Keys that record how the original was written, gamma_n_from_e_n or phi_requested, are not
// derived again from its resolved form.)
static bool derived_agrees(const nlohmann::json& given, const nlohmann::json& ours) {
  if (!given.is_object()) return false;
  for (auto it = given.begin(); it != given.end(); ++it)
    if (ours.contains(it.key()) && !about_equal(*it, ours.at(it.key()))) return false;
  return true;
}
Config parse_config(const nlohmann::json& j) {
  Config c;
  const bool has_derived = j.is_object() && j.contains("derived");
  if (has_derived) {
    nlohmann::json rest = j;
    rest.erase("derived");
    read_keys(rest, c);
  } else {
    read_keys(j, c);
  }
  check_relations(c);
  derive(c);
  c.resolved = keys_to_json(c);
  if (has_derived && !derived_agrees(j.at("derived"), c.derived))
    throw ConfigError("derived: not what this config derives (it is `shearcell validate`'s output for another config): "
                      "remove it, or validate again");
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
  if (c.e_n_requested > 0) c.contact.gamma_n = gamma_for_restitution(c.laws, c.contact, c.e_n_requested, m00, v);

  // Every pair must collide (not be overdamped); the reported ones get t_c and e_n.
  const std::vector<ContactPair> pairs = scene.pairs(c);
  nlohmann::json reported = nlohmann::json::object();
  for (const ContactPair& p : pairs) {
    const std::string key = p.report ? damping_key : p.key;
    if (const std::string why = collision_check(c.laws, c.contact, p.m_eff); !why.empty())
      throw ConfigError(key + ": " + why + " for " + p.name + " (m_eff = " + number_text(p.m_eff) + " kg)");
    if (!p.report) continue;
    const Collision f = formula_collision(c.laws, c.contact, p.m_eff, v);
    const Collision ex = exact_collision(c.laws, c.contact, p.m_eff, v);
    if (!std::isfinite(ex.t_c))
      throw ConfigError(key + ": gamma_n = " + number_text(c.contact.gamma_n) + " kg/s: a head-on collision of " + p.name +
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
    const double tp = formula_collision(c.laws, c.contact, p.m_eff, v).t_c;
    if (tp < tc) tc = tp, shortest = &p;
  }
  std::string tc_pair = shortest ? shortest->name : "";
  if (!shortest) {  // a lone particle without walls: no contact, species 0's pair
    tc = formula_collision(c.laws, c.contact, m00, v).t_c;
    tc_pair = c.species[0].name + "-" + c.species[0].name + " (no contact possible)";
  }
  const double floor = integrator_floor(c.integrator);
  const std::string integ = integrator_name(c.integrator);
  if (c.dt == 0) {
    if (c.tc_over_dt < floor)
      throw ConfigError("numerics.tc_over_dt: " + number_text(c.tc_over_dt) + " is below " + number_text(floor) +
                        ", the least t_c/dt the " + integ + " integrator resolves (docs/accuracy.md)");
    c.dt = tc / c.tc_over_dt;
  } else {
    c.tc_over_dt = tc / c.dt;
    if (c.tc_over_dt < floor)
      throw ConfigError("numerics.dt: t_c/dt = " + number_text(c.tc_over_dt) + " (t_c of " + tc_pair +
                        (shortest ? ", m_eff = " + number_text(shortest->m_eff) + " kg, its lighter mass set by " + shortest->key
                                  : std::string()) +
                        ") is below " + number_text(floor) + ", the least the " + integ + " integrator resolves; use dt <= " +
                        number_text(tc / floor) + (shortest ? " or a heavier disk" : ""));
  }
  if (c.snap_count > 0 && c.snap_interval < c.dt)
    throw ConfigError("output.snapshots.interval: " + number_text(c.snap_interval) +
                      " s is shorter than dt = " + number_text(c.dt) + " s");
  if (c.observables_interval < c.dt)
    throw ConfigError("output.observables_interval: shorter than dt = " + number_text(c.dt) + " s");

  c.derived["pairs"] = reported;
  c.derived["gamma_n"] = c.contact.gamma_n;
  if (c.e_n_requested > 0) c.derived["gamma_n_from_e_n"] = c.e_n_requested;
  // k_t is the spring's, the one tangential law with history (its elongation).
  c.derived["k_t"] = needs_history(c) ? c.contact.of<TangentialSpring>().k_t : 0.0;
  {
    const Schedule s = scene.schedule(c);
    s.check();
    check_run_size(c, s);
  }
  c.derived["dt"] = c.dt;
  c.derived["tc_over_dt"] = c.tc_over_dt;
  c.derived["tc_over_dt_pair"] = tc_pair;
  if (c.shear_time > 0) c.derived["shear_time"] = c.shear_time;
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
