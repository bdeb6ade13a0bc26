#include "io/config.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "model/derived.hpp"
#include "io/json_reader.hpp"

namespace shearcell {

namespace {

constexpr double kPaperPhi = 0.811;  // the paper's phi for Table II's 2511 + 400 disks

std::string fmt(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

void positive(JsonReader& r, const std::string& k, double v) {
  if (!(v > 0)) r.fail(k, "must be > 0, got " + fmt(v));
}
void non_negative(JsonReader& r, const std::string& k, double v) {
  if (!(v >= 0)) r.fail(k, "must be >= 0, got " + fmt(v));
}

std::vector<Species> parse_species(JsonReader& top) {
  std::vector<Species> def = {{"small", 7.42e-3, 0.0036, 2511}, {"large", 8.99e-3, 0.005, 400}};
  if (!top.has("species")) {
    top.number("species", 0);  // mark as seen
    return def;
  }
  const auto& arr = top.raw("species");
  if (!arr.is_array() || arr.empty()) top.fail("species", "must be a non-empty list");
  std::vector<Species> out;
  for (size_t i = 0; i < arr.size(); ++i) {
    JsonReader s(arr[i], "species[" + std::to_string(i) + "]");
    const Species& d = def[std::min<size_t>(i, 1)];
    Species sp;
    sp.name = s.string("name", i < 2 ? d.name : "species" + std::to_string(i));
    sp.diameter = s.number("diameter", d.diameter);
    positive(s, "diameter", sp.diameter);
    sp.weight = s.number("weight", d.weight);
    positive(s, "weight", sp.weight);
    sp.count = static_cast<int>(s.integer("count", i < 2 ? d.count : 0));
    if (sp.count < 0) s.fail("count", "must be >= 0, got " + std::to_string(sp.count));
    s.finish();
    out.push_back(sp);
  }
  return out;
}

RingConfig parse_ring(JsonReader r, RingConfig d) {
  d.radius = r.number("radius", d.radius);
  positive(r, "radius", d.radius);
  d.omega = r.number("omega", d.omega);
  d.bump_radius = r.number("bump_radius", d.bump_radius);
  non_negative(r, "bump_radius", d.bump_radius);
  d.bump_spacing = r.number("bump_spacing", d.bump_spacing);
  positive(r, "bump_spacing", d.bump_spacing);
  if (d.bump_radius > 0 && d.bump_spacing < 1e-9) r.fail("bump_spacing", "too small");
  d.bump_offset = r.number("bump_offset", d.bump_offset);
  if (std::abs(d.bump_offset) > d.bump_radius)
    r.fail("bump_offset", "must lie within +-bump_radius, got " + fmt(d.bump_offset));
  r.finish();
  return d;
}

std::vector<ParticleSpec> parse_particles(JsonReader& top) {
  const auto& arr = top.raw("particles");
  if (!arr.is_array() || arr.empty()) top.fail("particles", "must be a non-empty list");
  std::vector<ParticleSpec> out;
  for (size_t i = 0; i < arr.size(); ++i) {
    JsonReader p(arr[i], "particles[" + std::to_string(i) + "]");
    auto pair = [&](const char* k, bool required, double& a, double& b) {
      if (!p.has(k)) {
        if (required) p.fail(k, "missing value");
        p.number(k, 0);
        return;
      }
      const auto& v = p.raw(k);
      if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
        p.fail(k, "must be a list of two numbers, got " + v.dump());
      a = v[0].get<double>();
      b = v[1].get<double>();
    };
    ParticleSpec s;
    pair("position", true, s.x, s.y);
    pair("velocity", false, s.vx, s.vy);
    s.spin = p.number("spin", 0);
    s.radius = p.number_required("radius");
    positive(p, "radius", s.radius);
    s.mass = p.number("mass", 0);
    non_negative(p, "mass", s.mass);
    s.species = static_cast<int>(p.integer("species", 0));
    p.finish();
    out.push_back(s);
  }
  return out;
}

}  // namespace

double small_diameter(const Config& c) { return c.species.front().diameter; }

double mass_of(const Config& c, int species, double radius) {
  if (c.mass_model == MassModel::Weight) return c.species.at(species).weight / c.gravity;
  return c.density * c.height * M_PI * radius * radius;
}

static nlohmann::json to_json(const Config& c);
static void derive(Config& c);

Config parse_config(const nlohmann::json& j) {
  JsonReader top(j, "");
  Config c;
  c.scene = top.choice("scene", "couette", {"couette", "particles"}) == "couette" ? Scene::Couette
                                                                                    : Scene::Particles;
  const long seed = top.integer("seed", 1);
  if (seed < 0) top.fail("seed", "must be >= 0");
  c.seed = static_cast<std::uint64_t>(seed);
  c.species = parse_species(top);
  c.mass_model = top.choice("mass_model", "weight", {"weight", "density"}) == "weight"
                     ? MassModel::Weight : MassModel::Density;
  c.density = top.number("density", c.density);
  positive(top, "density", c.density);
  c.height = top.number("height", c.height);
  positive(top, "height", c.height);
  c.gravity = top.number("gravity", c.gravity);
  positive(top, "gravity", c.gravity);

  {
    JsonReader r = top.object("contact");
    c.normal_law = r.choice("normal_law", "paper", {"paper", "clamp"}) == "paper" ? NormalLaw::Paper
                                                                                  : NormalLaw::Clamp;
    c.law.k_n = r.number("k_n", 352.1);
    positive(r, "k_n", c.law.k_n);
    if (r.has("gamma_n") && r.has("e_n")) r.fail("e_n", "give either gamma_n or e_n, not both");
    c.law.gamma_n = r.number("gamma_n", 0.19);
    non_negative(r, "gamma_n", c.law.gamma_n);
    c.e_n_requested = r.number("e_n", -1);
    if (r.has("e_n") && !(c.e_n_requested > 0 && c.e_n_requested <= 1))
      r.fail("e_n", "must be in (0, 1], got " + fmt(c.e_n_requested));
    const std::string tl = r.choice("tangential_law", "regularized",
                                    {"regularized", "coulomb", "spring", "none"});
    c.tangential_law = tl == "regularized" ? TangentialLaw::Regularized
                       : tl == "coulomb"   ? TangentialLaw::Coulomb
                       : tl == "spring"    ? TangentialLaw::Spring
                                           : TangentialLaw::None;
    c.law.gamma_t = r.number("gamma_t", 0.15);
    non_negative(r, "gamma_t", c.law.gamma_t);
    c.alpha = r.number("alpha", 0.5);
    non_negative(r, "alpha", c.alpha);
    if (c.tangential_law == TangentialLaw::Spring && !(c.alpha > 0))
      r.fail("alpha", "must be > 0 with tangential_law \"spring\" (k_t = alpha k_n)");
    c.law.k_t = c.alpha * c.law.k_n;
    c.mu_disk = r.number("mu_disk", 0.44);
    non_negative(r, "mu_disk", c.mu_disk);
    c.mu_wall = r.number("mu_wall", 0.44);
    non_negative(r, "mu_wall", c.mu_wall);
    c.mu_bump = r.number("mu_bump", 0.44);
    non_negative(r, "mu_bump", c.mu_bump);
    r.finish();
  }
  {
    JsonReader r = top.object("bottom_friction");
    c.mu_bottom = r.number("mu", 0);
    non_negative(r, "mu", c.mu_bottom);
    c.v_reg = r.number("v_reg", 1e-5);
    positive(r, "v_reg", c.v_reg);
    r.finish();
  }
  {
    JsonReader r = top.object("walls");
    c.walls_enabled = r.boolean("enabled", c.scene == Scene::Couette);
    if (c.scene == Scene::Couette && !c.walls_enabled)
      r.fail("enabled", "the couette scene needs its rings");
    c.inner = parse_ring(r.object("inner"), c.inner);
    c.outer = parse_ring(r.object("outer"), c.outer);
    if (c.outer.radius <= c.inner.radius)
      r.fail("outer.radius", "must exceed inner.radius (" + fmt(c.inner.radius) + ")");
    r.finish();
  }
  double dmax = 0;
  for (const auto& s : c.species) dmax = std::max(dmax, s.diameter);
  {
    JsonReader r = top.object("fill");
    c.lattice_spacing = r.number("lattice_spacing", dmax);
    if (c.lattice_spacing < dmax * (1 - 1e-12))
      r.fail("lattice_spacing", "must be >= the largest diameter (" + fmt(dmax) +
                                    " m), or the lattice starts with overlaps");
    c.initial_speed = r.number("initial_speed", 0.01);
    non_negative(r, "initial_speed", c.initial_speed);
    c.phi = r.number("phi", -1);
    if (r.has("phi") && !(c.phi > 0 && c.phi < 0.91))
      r.fail("phi", "must be in (0, 0.91), got " + fmt(c.phi));
    c.phi_definition = r.choice("phi_definition", "paper", {"paper", "geometric"});
    r.finish();
  }
  {
    JsonReader r = top.object("protocol");
    c.compression_rate = r.number("compression_rate", 0.01);
    positive(r, "compression_rate", c.compression_rate);
    c.relax_time = r.number("relax_time", 2.0);
    non_negative(r, "relax_time", c.relax_time);
    if (r.has("shear_time") && r.has("shear_revolutions"))
      r.fail("shear_time", "give either shear_time or shear_revolutions, not both");
    c.shear_revolutions = r.number("shear_revolutions", 2);
    positive(r, "shear_revolutions", c.shear_revolutions);
    c.shear_time = r.number("shear_time", 0);
    if (r.has("shear_time")) positive(r, "shear_time", c.shear_time);
    const double w = std::max(std::abs(c.inner.omega), std::abs(c.outer.omega));
    if (c.shear_time == 0) {
      if (w == 0) r.fail("shear_time", "missing value: no ring rotates, so revolutions are undefined");
      c.shear_time = c.shear_revolutions * 2 * M_PI / w;
    } else {
      c.shear_revolutions = w > 0 ? c.shear_time * w / (2 * M_PI) : 0;
    }
    r.finish();
  }
  {
    JsonReader r = top.object("numerics");
    if (r.has("dt") && r.has("tc_over_dt")) r.fail("dt", "give either dt or tc_over_dt, not both");
    c.dt = r.number("dt", 0);
    if (r.has("dt")) positive(r, "dt", c.dt);
    c.tc_over_dt = r.number("tc_over_dt", 60);
    const std::string in = r.choice("integrator", "verlet", {"verlet", "gear", "euler"});
    c.integrator = in == "verlet" ? Integrator::Verlet : in == "gear" ? Integrator::Gear : Integrator::Euler;
    c.skin = r.number("skin", 0.1 * c.species.front().diameter);
    positive(r, "skin", c.skin);
    c.near_skin = r.number("near_skin", c.skin / 40);
    positive(r, "near_skin", c.near_skin);
    if (c.near_skin > c.skin)
      r.fail("near_skin", "must be at most numerics.skin (" + fmt(c.skin) + " m), got " + fmt(c.near_skin) +
                              ": the near list is selected from the table");
    c.max_overlap_fraction = r.number("max_overlap_fraction", 0.5);
    if (!(c.max_overlap_fraction > 0 && c.max_overlap_fraction <= 1))
      r.fail("max_overlap_fraction", "must be in (0, 1], got " + fmt(c.max_overlap_fraction));
    r.finish();
  }
  {
    JsonReader r = top.object("output");
    JsonReader s = r.object("snapshots");
    c.snap_start = s.number("start", c.scene == Scene::Couette ? 62.8 : 0.0);
    non_negative(s, "start", c.snap_start);
    c.snap_interval = s.number("interval", 0.2);
    positive(s, "interval", c.snap_interval);
    const long n = s.integer("count", 300);
    if (n < 0) s.fail("count", "must be >= 0");
    c.snap_count = static_cast<int>(n);
    s.finish();
    c.write_contacts = r.boolean("contacts", false);
    c.observables_interval = r.number("observables_interval", 0.5);
    positive(r, "observables_interval", c.observables_interval);
    c.checkpoint_interval = r.number("checkpoint_interval", 30);
    positive(r, "checkpoint_interval", c.checkpoint_interval);
    c.progress_interval = r.number("progress_interval", 10);
    positive(r, "progress_interval", c.progress_interval);
    c.author = r.string("author", "shearcell");
    r.finish();
  }
  if (c.scene == Scene::Particles) {
    c.particles = parse_particles(top);
    for (size_t i = 0; i < c.particles.size(); ++i)
      if (c.particles[i].species < 0 || c.particles[i].species >= static_cast<int>(c.species.size()))
        throw ConfigError("particles[" + std::to_string(i) + "].species: no such species");
  } else if (top.has("particles")) {
    top.fail("particles", "only allowed with scene \"particles\"");
  }
  top.finish();
  derive(c);
  c.resolved = to_json(c);
  return c;
}

// Checks that need several keys at once, and the derived t_c, e_n, dt.
static void derive(Config& c) {
  const double m0 = mass_of(c, 0, c.species[0].diameter / 2);
  const double m00 = m0 / 2;  // two species-0 disks
  if (c.e_n_requested > 0) c.law.gamma_n = gamma_for_restitution(c.law.k_n, c.e_n_requested, m00);
  nlohmann::json pairs = nlohmann::json::object();
  auto report = [&](const std::string& name, double meff) {
    if (c.law.gamma_n >= critical_damping(c.law.k_n, meff))
      throw ConfigError(std::string(c.e_n_requested > 0 ? "contact.e_n" : "contact.gamma_n") +
                        ": gamma_n = " + fmt(c.law.gamma_n) + " kg/s is at or above critical damping (" +
                        fmt(critical_damping(c.law.k_n, meff)) + ") for " + name +
                        ": no collision, t_c and e_n undefined");
    const Collision lin = linear_oscillator(c.law.k_n, c.law.gamma_n, meff);
    const Collision ex = head_on(c.normal_law, c.law.k_n, c.law.gamma_n, meff);
    pairs[name] = {{"m_eff", meff}, {"t_c", lin.t_c}, {"e_n", lin.e_n},
                   {"t_c_exact", ex.t_c}, {"e_n_exact", ex.e_n}};
  };
  for (size_t a = 0; a < c.species.size(); ++a) {
    const double ma = mass_of(c, static_cast<int>(a), c.species[a].diameter / 2);
    for (size_t b = a; b < c.species.size(); ++b) {
      const double mb = mass_of(c, static_cast<int>(b), c.species[b].diameter / 2);
      report(c.species[a].name + "-" + c.species[b].name, ma * mb / (ma + mb));
    }
    report(c.species[a].name + "-wall", ma);
  }
  const double tc = linear_oscillator(c.law.k_n, c.law.gamma_n, m00).t_c;
  if (c.dt == 0) {
    if (!(c.tc_over_dt >= 5))
      throw ConfigError("numerics.tc_over_dt: must be >= 5 (a contact needs several steps), got " +
                        fmt(c.tc_over_dt));
    c.dt = tc / c.tc_over_dt;
  } else {
    c.tc_over_dt = tc / c.dt;
    if (c.tc_over_dt < 5)
      throw ConfigError("numerics.dt: t_c/dt = " + fmt(c.tc_over_dt) + " is below 5; use dt <= " +
                        fmt(tc / 5));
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
  c.derived["shear_time"] = c.shear_time;
}

static nlohmann::json ring_json(const RingConfig& r) {
  return {{"radius", r.radius}, {"omega", r.omega}, {"bump_radius", r.bump_radius},
          {"bump_spacing", r.bump_spacing}, {"bump_offset", r.bump_offset}};
}

static nlohmann::json to_json(const Config& c) {
  using nlohmann::json;
  json sp = json::array();
  for (const auto& s : c.species)
    sp.push_back({{"name", s.name}, {"diameter", s.diameter}, {"weight", s.weight}, {"count", s.count}});
  const char* tl[] = {"none", "regularized", "coulomb", "spring"};
  const char* in[] = {"verlet", "gear", "euler"};
  json j = {
      {"scene", c.scene == Scene::Couette ? "couette" : "particles"},
      {"seed", c.seed},
      {"species", sp},
      {"mass_model", c.mass_model == MassModel::Weight ? "weight" : "density"},
      {"density", c.density}, {"height", c.height}, {"gravity", c.gravity},
      {"contact", {{"normal_law", c.normal_law == NormalLaw::Paper ? "paper" : "clamp"},
                   {"k_n", c.law.k_n}, {"gamma_n", c.law.gamma_n},
                   {"tangential_law", tl[static_cast<int>(c.tangential_law)]},
                   {"gamma_t", c.law.gamma_t}, {"alpha", c.alpha},
                   {"mu_disk", c.mu_disk}, {"mu_wall", c.mu_wall}, {"mu_bump", c.mu_bump}}},
      {"bottom_friction", {{"mu", c.mu_bottom}, {"v_reg", c.v_reg}}},
      {"walls", {{"enabled", c.walls_enabled}, {"inner", ring_json(c.inner)}, {"outer", ring_json(c.outer)}}},
      {"fill", {{"lattice_spacing", c.lattice_spacing}, {"initial_speed", c.initial_speed},
                {"phi", nullptr}, {"phi_definition", c.phi_definition}}},  // phi is applied: counts
      {"protocol", {{"compression_rate", c.compression_rate}, {"relax_time", c.relax_time},
                    {"shear_time", c.shear_time}}},
      {"numerics", {{"dt", c.dt}, {"integrator", in[static_cast<int>(c.integrator)]},
                    {"skin", c.skin}, {"near_skin", c.near_skin}, {"max_overlap_fraction", c.max_overlap_fraction}}},
      {"output", {{"snapshots", {{"start", c.snap_start}, {"interval", c.snap_interval}, {"count", c.snap_count}}},
                  {"contacts", c.write_contacts}, {"observables_interval", c.observables_interval},
                  {"checkpoint_interval", c.checkpoint_interval}, {"progress_interval", c.progress_interval},
                  {"author", c.author}}},
  };
  if (c.scene == Scene::Particles) {
    json ps = json::array();
    for (const auto& p : c.particles)
      ps.push_back({{"position", {p.x, p.y}}, {"velocity", {p.vx, p.vy}}, {"spin", p.spin},
                    {"radius", p.radius}, {"mass", p.mass}, {"species", p.species}});
    j["particles"] = ps;
  }
  return j;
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
