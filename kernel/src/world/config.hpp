// The resolved run configuration: every default filled in, every value checked. What a
// scene and the world read; parsing and validation (io/config.hpp) fill it, and the
// key-by-key reference is docs/config.md.
#pragma once
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/laws/laws.hpp"
#include "model/table_ii.hpp"
#include "model/walls.hpp"

namespace shearcell {

// Bad input: the message starts with the offending key.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class MassModel { Weight, Density };

struct Species {
  std::string name;
  double diameter;
  double weight;
  int count;
};

struct ParticleSpec {
  double x, y, vx = 0, vy = 0, spin = 0, radius, mass = 0;  // mass 0: from the mass model
  int species = 0;
};

struct Config {
  std::size_t scene = 0;  // index into Scenes (world/scenes.hpp)
  std::uint64_t seed = 1;
  std::vector<Species> species;
  MassModel mass_model = MassModel::Weight;
  double density = 1060, height = 0.006, gravity = 9.81;

  LawChoice laws;             // indices into the law lists of model/laws/laws.hpp
  ContactParams contact;      // the keys contact.*, each law's own resolved
  double e_n_requested = -1;  // < 0: gamma_n given
  double mu_disk = table_ii::kFriction, mu_wall = table_ii::kFriction, mu_bump = table_ii::kFriction;

  double mu_bottom = 0.0, v_reg = 1e-5;

  bool walls_enabled = true;
  RingConfig inner{table_ii::kInnerRadius, table_ii::kInnerOmega}, outer{table_ii::kOuterRadius, 0.0};

  double lattice_spacing = 0;  // resolved: largest diameter by default
  double initial_speed = 0.01;
  double phi = -1;             // < 0: counts given
  std::string phi_definition = "paper";

  double compression_rate = 0.01, relax_time = 2.0;
  int compression_steps = 1;        // strokes of the outer ring, with compression_pause after each but the last
  double compression_pause = 0.0;   // s
  bool rotate_in_preparation = false;  // the rings turn during compression and relaxation too
  std::size_t prep_tangential = 0;  // 0: contact.tangential_law; k: TangentialLaws[k - 1] before the shear
  double shear_time = 0;       // resolved from revolutions if not given
  double shear_revolutions = 2;

  std::string preset;          // numerics.preset (numerics/presets.hpp); empty: none given
  double dt = 0;               // resolved
  double tc_over_dt = 60;
  std::size_t integrator = 0;  // index into Integrators (numerics/integrators.hpp)
  double skin = 0;             // resolved: 0.1 d_small
  double near_skin = 0;        // resolved: skin / 40
  double max_overlap_fraction = 0.5;
  int threads = 1;             // numerics.threads: chunks of the force pass (numerics/chunks.hpp)

  double snap_start = 62.8, snap_interval = 0.2;
  int snap_count = 300;
  bool write_contacts = false;
  double observables_interval = 0.5;
  double checkpoint_interval = 30;
  double progress_interval = 10;
  std::string author = "shearcell";

  std::vector<ParticleSpec> particles;
  // The chosen scene's own keys (world/scene.hpp, SceneKey) by full path, "cooling.time".
  std::map<std::string, double> scene_numbers;
  double scene_number(const std::string& path) const;  // throws std::logic_error if not read

  // Derived, for metadata.
  nlohmann::json derived;
  nlohmann::json resolved;  // the config as JSON with every default
};

double small_diameter(const Config& c);
// The contact law before the shear starts (protocol.preparation_tangential_law), and whether
// any law of the run keeps a spring elongation per contact.
LawChoice preparation_laws(const Config& c);
bool needs_history(const Config& c);
double mass_of(const Config& c, int species, double radius);

}  // namespace shearcell
