// THE table of kernel config keys (see keys.hpp): one entry per key, in parse order.
// Defaults are the paper's Table II. Units are SI, written ASCII ("N m-1").
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "base/number_text.hpp"
#include "io/config.hpp"
#include "io/key_builder.hpp"
#include "model/laws/laws.hpp"
#include "model/table_ii.hpp"
#include "numerics/integrators.hpp"
#include "numerics/presets.hpp"
#include "world/scene.hpp"
#include "world/scenes.hpp"

namespace shearcell {

namespace {

using namespace keydef;
using nlohmann::json;

// The choices of a key that picks one type of a list (laws, integrators).
template <class List>
std::vector<KeyChoice> choices_of(List list) {
  std::vector<KeyChoice> out;
  for (const auto& [name, doc] : names_of(list)) out.push_back({name, doc});
  return out;
}

// A preparation law: the run's own, or one of the tangential laws.
std::vector<KeyChoice> preparation_choices() {
  std::vector<KeyChoice> out = {{"same", "contact.tangential_law throughout"}};
  for (const KeyChoice& k : choices_of(TangentialLaws{})) out.push_back(k);
  return out;
}

// A per-scene default, for the docs: "couette: true, particles: false".
template <class F>
std::string per_scene(F f) {
  std::string out;
  for_each_type(Scenes{}, [&](auto t) {
    static const typename decltype(t)::type scene;
    out += (out.empty() ? "" : ", ") + std::string(decltype(t)::type::name) + ": " + f(static_cast<const Scene&>(scene));
  });
  return out;
}

// k_n's unit under each elastic law.
std::string stiffness_unit() {
  std::string u;
  for_each_type(ElasticLaws{}, [&](auto e) {
    u += (u.empty() ? "" : ", ") + std::string(decltype(e)::type::unit) + " (" + decltype(e)::type::name + ")";
  });
  return u;
}

// Table II's two values of a species field, for the docs: "small, large".
template <class F>
std::string table_pair(F text) {
  return text(table_ii::kSpecies[0]) + ", " + text(table_ii::kSpecies[1]);
}

// Per-index default of a species field: Table II for the first two, `beyond` after them
// (null: required).
template <class F>
auto species_default(F field, json beyond) {
  return [field, beyond](const Config&, std::size_t i) -> json { return i < 2 ? json(field(table_ii::kSpecies[i])) : beyond; };
}

// The keys the laws of a list own (model/laws/params.hpp), in list order; each key's default
// is its law's Params initialiser.
template <class List>
std::vector<Key> law_keys(List list, const std::string& choice) {
  std::vector<Key> out;
  for_each_type(list, [&](auto t) {
    using L = typename decltype(t)::type;
    for (const auto& k : shearcell::law_keys<L>()) {
      auto field = k.field;
      K b = number(std::string("contact.") + k.key,
                   [field](Config& c, std::size_t) -> double& { return c.contact.template of<L>().*field; })
                .unit(k.unit).def(law_params_t<L>{}.*field)
                .doc(std::string(k.doc) + " (read with " + choice + " " + L::name + ")");
      if (k.lo_open) b.gt(k.lo);
      else b.ge(k.lo);
      out.push_back(b);
    }
  });
  return out;
}

// Each scene's shared_keys (world/scene.hpp) tagged with it as well. A name that is no key, or
// a key every scene accepts already, is a scene's bug, refused when the table is built.
void tag_shared_keys(std::vector<Key>& table) {
  for_each_type(Scenes{}, [&](auto t) {
    using S = typename decltype(t)::type;
    for (const char* name : shearcell::scene_shared_keys<S>()) {
      const auto k = std::find_if(table.begin(), table.end(), [&](const Key& key) { return key.path == name; });
      if (k == table.end()) throw std::logic_error(std::string(S::name) + "::shared_keys: no key " + name);
      if (k->scenes.empty())
        throw std::logic_error(std::string(S::name) + "::shared_keys: " + name + " is allowed with every scene already");
      if (!k->allowed_in(S::name)) k->scenes.emplace_back(S::name);
    }
  });
}

// The keys the scenes own (world/scene.hpp): a section <name> per scene that declares any, its
// numbers under it, each allowed with that scene only; each default is the declaration's.
std::vector<Key> scene_own_keys() {
  std::vector<Key> out;
  for_each_type(Scenes{}, [&](auto t) {
    using S = typename decltype(t)::type;
    const auto keys = shearcell::scene_keys<S>();
    if (keys.empty()) return;
    out.push_back(object(S::name, std::string("the ") + S::name + " scene's own keys"));
    for (const SceneKey& k : keys) {
      const std::string path = std::string(S::name) + "." + k.key;
      K b = number(path, [path](Config& c, std::size_t) -> double& { return c.scene_numbers[path]; })
                .unit(k.unit).def(k.def).scene(S::name).doc(k.doc);
      if (k.lo_open) b.gt(k.lo);
      else b.ge(k.lo);
      out.push_back(b);
    }
  });
  return out;
}

// Puts `keys` right after the key `path` of t.
void splice_after(std::vector<Key>& t, const std::string& path, const std::vector<Key>& keys) {
  auto at = std::find_if(t.begin(), t.end(), [&](const Key& k) { return k.path == path; });
  if (at == t.end()) throw std::logic_error("key table: no key " + path + " to splice the laws' keys after");
  t.insert(at + 1, keys.begin(), keys.end());
}

std::vector<Key> ring_keys(const std::string& ring, double radius, double omega, const std::string& what) {
  const std::string p = "walls." + ring;
  const bool in = ring == "inner";
  auto R = [in](Config& c) -> RingConfig& { return in ? c.inner : c.outer; };
  return {
      object(p, what),
      number(p + ".radius", [R](Config& c, std::size_t) -> double& { return R(c).radius; })
          .unit("m").def(radius).gt(0)
          .doc(in ? "radius of the smooth cylinder" : "radius of the smooth cylinder after compression"),
      number(p + ".omega", [R](Config& c, std::size_t) -> double& { return R(c).omega; })
          .unit("s-1").def(omega).scene("couette").scene("particles")
          .doc("angular velocity during shear, counter-clockwise positive"),
      number(p + ".bump_radius", [R](Config& c, std::size_t) -> double& { return R(c).bump_radius; })
          .unit("m").def(1e-3).ge(0).doc("radius of the bumps glued to the ring; 0: a smooth ring"),
      number(p + ".bump_spacing", [R](Config& c, std::size_t) -> double& { return R(c).bump_spacing; })
          .unit("m").def(5e-3).gt(0).doc("arc length between bump centres"),
      number(p + ".bump_offset", [R](Config& c, std::size_t) -> double& { return R(c).bump_offset; })
          .unit("m").def(0.0)
          .doc("bump centre radius minus ring radius, within +-bump_radius; 0: half of each bump in the gap"),
  };
}

// A field of the config's preset, or `otherwise` when it names none.
template <class T>
T preset_or(const Config& c, T Preset::*field, T otherwise) {
  const Preset* p = find_preset(c.preset);
  return p ? p->*field : otherwise;
}

// numerics.preset: absent unless given (the resolved config then carries null), so that a
// config without it resolves as before; its x-presets annotation is what the workflow expands.
Key preset_key() {
  std::vector<KeyChoice> choices;
  json sets = json::object();
  for (const Preset& p : kPresets) {
    choices.push_back({p.name, p.doc});
    sets[p.name] = {{"numerics.integrator", p.integrator}, {"numerics.tc_over_dt", p.tc_over_dt}};
  }
  K b = choice("numerics.preset", choices, FIELD(c.preset))
            .absent("numerics.tc_over_dt and numerics.integrator take their own defaults")
            .annotate("x-presets", sets)
            .doc("a named numerical setting (docs/accuracy.md): sets numerics.integrator and numerics.tc_over_dt "
                 "where the config does not give them (numerics.dt suppresses its t_c/dt)");
  b.k.get = [](const Config& c, std::size_t) { return c.preset.empty() ? json(nullptr) : json(c.preset); };
  return b;
}

std::vector<Key> make_table() {
  std::vector<Key> t = {
      choice("scene", choices_of(Scenes{}), FIELD(c.scene))
          .def("couette").doc("what is simulated"),
      integer("seed", FIELD(c.seed)).def(1).ge(0).le(9007199254740991.0)
          .doc("seeds the species order and the initial velocities (a run is deterministic)"),

      list("species", FIELD(c.species), 2)
          .derived("two: small and large, Table II", nullptr)
          .doc("disk species; the first is the reference one (d_small, and the pair e_n gives gamma_n for)"),
      string("species[].name", FIELD(c.species[i].name))
          .derived(table_pair([](const table_ii::SpeciesRow& s) { return std::string(s.name); }) + " (Table II), species<i> after",
                   [](const Config&, std::size_t i) -> json {
                     return i < 2 ? json(table_ii::kSpecies[i].name) : json("species" + std::to_string(i));
                   })
          .doc("label"),
      number("species[].diameter", FIELD(c.species[i].diameter))
          .unit("m").gt(0)
          .derived(table_pair([](const table_ii::SpeciesRow& s) { return number_text(s.diameter); }) + " (Table II); required after",
                   species_default([](const table_ii::SpeciesRow& s) { return s.diameter; }, nullptr))
          .doc("disk diameter"),
      number("species[].weight", FIELD(c.species[i].weight))
          .unit("N").gt(0)
          .derived(table_pair([](const table_ii::SpeciesRow& s) { return number_text(s.weight); }) + " (Table II); required after",
                   species_default([](const table_ii::SpeciesRow& s) { return s.weight; }, nullptr))
          .doc("weight G of one disk: the bottom friction, and m = G/g"),
      integer("species[].count", FIELD(c.species[i].count))
          .ge(0).le(2147483647.0)
          .derived(table_pair([](const table_ii::SpeciesRow& s) { return std::to_string(s.count); }) + " (Table II); 0 after", species_default([](const table_ii::SpeciesRow& s) { return s.count; }, 0))
          .doc("number of disks (couette); with fill.phi the counts are scaled, keeping their ratio"),

      choice("mass_model", {{"weight", "m = G/g, the only reading that gives Table II's t_c and e_n"},
                            {"density", "m = density height pi a^2"}},
             FIELD(c.mass_model))
          .def("weight").doc("how a disk's mass follows from its species"),
      number("density", FIELD(c.density)).unit("kg m-3").def(1060.0).gt(0).doc("for mass_model density"),
      number("height", FIELD(c.height)).unit("m").def(0.006).gt(0).doc("disk height, for mass_model density"),
      number("gravity", FIELD(c.gravity)).unit("m s-2").def(9.81).gt(0)
          .doc("g, for m = G/g and the bottom friction"),

      object("contact", "the contact law (Eqs. 1-6)"),
      choice("contact.elastic_law", choices_of(ElasticLaws{}), FIELD(c.laws.elastic))
          .def("linear").doc("the elastic normal force"),
      choice("contact.normal_law", choices_of(DampingLaws{}), FIELD(c.laws.damping))
          .def("paper").doc("the normal dashpot, and its rule where the normal force would attract"),
      number("contact.k_n", FIELD(c.contact.k_n)).unit(stiffness_unit()).def(table_ii::kStiffness).gt(0)
          .doc("normal stiffness, Eq. 1"),
      number("contact.gamma_n", FIELD(c.contact.gamma_n)).unit("kg s-1").def(table_ii::kNormalDamping).ge(0)
          .doc("normal damping, Eq. 2"),
      number("contact.e_n", FIELD(c.e_n_requested)).gt(0).le(1)
          .absent("contact.gamma_n applies").exclusive("contact.gamma_n").omit()
          .doc("restitution of a species-0 pair, from which gamma_n is derived (linear law: the paper's formula; "
               "a law whose t_c depends on the speed: its exact collision at the scene's impact speed)"),
      choice("contact.tangential_law", choices_of(TangentialLaws{}), FIELD(c.laws.tangential))
          .def("regularized").doc("the tangential force"),
      number("contact.mu_disk", FIELD(c.mu_disk)).def(table_ii::kFriction).ge(0).doc("Coulomb coefficient disk-disk"),
      number("contact.mu_wall", FIELD(c.mu_wall)).def(table_ii::kFriction).ge(0).doc("Coulomb coefficient disk-smooth ring"),
      number("contact.mu_bump", FIELD(c.mu_bump)).def(table_ii::kFriction).ge(0).doc("Coulomb coefficient disk-bump"),

      object("bottom_friction", "friction with the bottom plate, Eq. 7"),
      number("bottom_friction.mu", FIELD(c.mu_bottom)).def(0.0).ge(0).doc("mu_bottom; 0 switches the pass off"),
      number("bottom_friction.v_reg", FIELD(c.v_reg)).unit("m s-1").def(1e-5).gt(0)
          .doc("below this speed the force is mu G v / v_reg, so a disk at rest stays at rest"),

      object("walls", "the two rings"),
      boolean("walls.enabled", FIELD(c.walls_enabled))
          .derived(per_scene([](const Scene& s) { return s.walls_by_default() ? "true" : "false"; }),
                   [](const Config& c, std::size_t) -> json { return scene_of(c).walls_by_default(); })
          .doc("both rings present"),
  };
  // The laws' own keys: the elastic and damping laws' after the normal contact's, the
  // tangential laws' after the key that chooses one.
  std::vector<Key> normal = law_keys(ElasticLaws{}, "contact.elastic_law");
  for (const Key& k : law_keys(DampingLaws{}, "contact.normal_law")) normal.push_back(k);
  splice_after(t, "contact.e_n", normal);
  splice_after(t, "contact.tangential_law", law_keys(TangentialLaws{}, "contact.tangential_law"));
  for (auto& k : ring_keys("inner", table_ii::kInnerRadius, table_ii::kInnerOmega, "the inner ring (rotating in the paper)")) t.push_back(k);
  for (auto& k : ring_keys("outer", table_ii::kOuterRadius, 0.0, "the outer ring (at rest in the paper)")) t.push_back(k);
  const std::vector<Key> rest = {
      object("fill", "the couette fill: a triangular lattice in an enlarged annulus, compressed to the rings"),
      number("fill.lattice_spacing", FIELD(c.lattice_spacing)).unit("m").gt(0)
          .derived("the largest species diameter",
                   [](const Config& c, std::size_t) -> json {
                     double d = 0;
                     for (const auto& s : c.species) d = std::max(d, s.diameter);
                     return d;
                   })
          .doc("lattice spacing a, at least the largest diameter"),
      number("fill.initial_speed", FIELD(c.initial_speed)).unit("m s-1").def(0.01).ge(0).scene("couette")
          .doc("each disk starts at this speed in a random direction"),
      number("fill.phi", FIELD(c.phi)).gt(0).lt(0.91).scene("couette")
          .absent("the species counts apply").null_in_resolved()
          .doc("target packing fraction: scales the species counts (ratio kept); resolved as counts, phi null"),
      choice("fill.phi_definition",
             {{"paper", "phi is the paper's number, proportional to the disk count: geometric phi = 0.9911 phi"},
              {"geometric", "phi is the disk area over the annulus area"}},
             FIELD(c.phi_definition))
          .def("paper").scene("couette").doc("how fill.phi is read (docs/config.md, packing fraction)"),

      object("protocol", "the phases of the run (couette: compression, relaxation, shear; particles: shear)"),
      number("protocol.compression_rate", FIELD(c.compression_rate)).unit("m s-1").def(0.01).gt(0).scene("couette")
          .doc("speed at which the outer ring moves in to walls.outer.radius (the phase compression)"),
      number("protocol.relax_time", FIELD(c.relax_time)).unit("s").def(2.0).ge(0).scene("couette")
          .doc("rings at rest after compression (the phase relaxation)"),
      integer("protocol.compression_steps", FIELD(c.compression_steps)).def(1).ge(1).le(1000).scene("couette")
          .doc("the outer ring moves in by this many equal strokes, resting protocol.compression_pause after each "
               "but the last (a stepped compression: compress, relax, compress)"),
      number("protocol.compression_pause", FIELD(c.compression_pause)).unit("s").def(0.0).ge(0).le(1e6)
          .scene("couette").doc("rest between two strokes of a stepped compression"),
      boolean("protocol.rotate_in_preparation", FIELD(c.rotate_in_preparation)).def(false).scene("couette")
          .doc("the rings turn at their omega during compression and relaxation as well (the wheel already "
               "turning while the packing forms); their angle is omega (t - shear start) throughout"),
      choice("protocol.preparation_tangential_law", preparation_choices(), FIELD(c.prep_tangential)).def("same")
          .scene("couette")
          .doc("the tangential force before the shear starts (compression and relaxation), e.g. static friction "
               "(spring, k_t = contact.alpha k_n) while the packing forms and contact.tangential_law after"),
      number("protocol.shear_revolutions", FIELD(c.shear_revolutions)).def(2.0).gt(0).omit().scene("couette").scene("particles")
          .doc("length of the shear phase in revolutions of the faster ring"),
      number("protocol.shear_time", FIELD(c.shear_time)).unit("s").gt(0)
          .absent("shear_revolutions / (|omega| / 2 pi) of the faster ring").exclusive("protocol.shear_revolutions")
          .scene("couette").scene("particles")
          .doc("length of the phase shear (particles: the run's one phase)"),

      object("numerics", "time step, integrator, neighbour lists"),
      preset_key(),
      number("numerics.dt", FIELD(c.dt)).unit("s").gt(0)
          .absent("t_c / tc_over_dt").exclusive("numerics.tc_over_dt")
          .doc("time step"),
      number("numerics.tc_over_dt", FIELD(c.tc_over_dt)).ge(10).omit()
          .derived("the preset's, else " + number_text(table_ii::kTcOverDt) + " (Table II)",
                   [](const Config& c, std::size_t) -> json { return preset_or(c, &Preset::tc_over_dt, table_ii::kTcOverDt); })
          .doc("dt = t_c / tc_over_dt, t_c of the shortest contact (the lightest pair of disks, or a disk and a "
               "wall); at least 10, and 20 with gear (docs/accuracy.md)"),
      choice("numerics.integrator", choices_of(Integrators{}), FIELD(c.integrator))
          .derived(std::string("the preset's, else ") + table_ii::kIntegrator + " (Table II)",
                   [](const Config& c, std::size_t) -> json {
                     return std::string(preset_or<const char*>(c, &Preset::integrator, table_ii::kIntegrator));
                   })
          .doc("the time integrator"),
      number("numerics.skin", FIELD(c.skin)).unit("m").gt(0)
          .derived("0.1 species[0].diameter",
                   [](const Config& c, std::size_t) -> json { return 0.1 * c.species.front().diameter; })
          .doc("Verlet-table skin: the table is rebuilt when a particle has moved more than skin/2"),
      number("numerics.near_skin", FIELD(c.near_skin)).unit("m").gt(0)
          .derived("numerics.skin / 40", [](const Config& c, std::size_t) -> json { return c.skin / 40; })
          .doc("the force pass evaluates the table entries within this gap, refreshed when a disk moved half of "
               "it; at most skin (equal: no near list)"),
      number("numerics.max_overlap_fraction", FIELD(c.max_overlap_fraction)).def(0.5).gt(0).le(1)
          .doc("a run stops (exit 3) when an overlap exceeds this fraction of the smallest radius"),
      integer("numerics.threads", FIELD(c.threads)).def(1).ge(1).le(64)
          .doc("threads of this one run (OpenMP): the disk-disk force pass is cut into this many chunks with a "
               "force sum each, and the force sums and the Verlet/Euler step are split by disk. The chunks fix the "
               "order of the sums, so results are the same bits for a given value on any machine (built with or "
               "without OpenMP) but not between values; 1 gives the one-thread bits. Two runs side by side use two "
               "cores better than one run on two threads at the paper's size (docs/speed.md, \"Two cores\")"),

      object("output", "what the run writes"),
      object("output.snapshots", "snapshot schedule, times after the start of shear"),
      number("output.snapshots.start", FIELD(c.snap_start)).unit("s").ge(0)
          .derived(per_scene([](const Scene& s) { return json(s.snapshot_start_default()).dump(); }),
                   [](const Config& c, std::size_t) -> json { return scene_of(c).snapshot_start_default(); })
          .doc("first snapshot"),
      number("output.snapshots.interval", FIELD(c.snap_interval)).unit("s").def(0.2).gt(0)
          .doc("between snapshots, at least dt"),
      integer("output.snapshots.count", FIELD(c.snap_count)).def(300).ge(0).le(2147483647.0)
          .doc("number of snapshots, the last before the end of shear"),
      boolean("output.contacts", FIELD(c.write_contacts)).def(false).doc("write the contact list at each snapshot"),
      number("output.observables_interval", FIELD(c.observables_interval)).unit("s").def(0.5).gt(0)
          .doc("time-series sampling, whole run"),
      number("output.checkpoint_interval", FIELD(c.checkpoint_interval)).unit("s").def(30.0).gt(0)
          .doc("checkpoint every this much simulated time"),
      number("output.progress_interval", FIELD(c.progress_interval)).unit("s").def(10.0).gt(0)
          .doc("progress line on stderr every this many wall-clock seconds"),
      string("output.author", FIELD(c.author)).def("shearcell").doc("H5MD author"),

      list("particles", FIELD(c.particles), 0).required().scene("particles")
          .doc("the disks of a particles scene"),
      pair("particles[].position", FIELD(c.particles[i].x), FIELD(c.particles[i].y)).unit("m").required()
          .doc("centre [x, y]"),
      pair("particles[].velocity", FIELD(c.particles[i].vx), FIELD(c.particles[i].vy)).unit("m s-1")
          .def(json::array({0.0, 0.0})).doc("[vx, vy]"),
      number("particles[].spin", FIELD(c.particles[i].spin)).unit("s-1").def(0.0).doc("angular velocity omega_z"),
      number("particles[].radius", FIELD(c.particles[i].radius)).unit("m").gt(0).required().doc("radius"),
      integer("particles[].species", FIELD(c.particles[i].species)).def(0).ge(0).le(2147483647.0)
          .doc("index into species: its weight gives the mass (mass_model weight)"),
      number("particles[].mass", FIELD(c.particles[i].mass)).unit("kg").gt(0)
          .derived("from mass_model and the disk's species and radius",
                   [](const Config& c, std::size_t i) -> json {
                     const ParticleSpec& p = c.particles[i];
                     if (p.species >= static_cast<int>(c.species.size()))
                       throw ConfigError("particles[" + std::to_string(i) + "].species: no such species (" +
                                         std::to_string(c.species.size()) + " given)");
                     return mass_of(c, p.species, p.radius);
                   })
          .doc("mass"),
  };
  t.insert(t.end(), rest.begin(), rest.end());
  const std::vector<Key> scenes = scene_own_keys();
  t.insert(t.end(), scenes.begin(), scenes.end());
  tag_shared_keys(t);
  return t;
}

}  // namespace

const std::vector<Key>& config_keys() {
  static const std::vector<Key> table = make_table();
  return table;
}

}  // namespace shearcell
