// What is simulated: a scene builds the disks and rings, moves the rings, says how large the
// region is, and supplies the derived values the config needs (disk counts, the contact
// pairs it can form, the largest impact speed). One class per scene, each in its own file,
// listed in world/scenes.hpp; the `scene` key picks one.
//
// A scene's schedule lists its phases by name, in time order and contiguous from t = 0 to the
// end of the run (couette: compression, relaxation, shear; particles: shear), and names the
// one that is measured (Schedule::measured, kShear unless the scene says otherwise). The
// shared code knows no phase by name: snapshot times count from the measured phase's start,
// the preparation's contact law holds before it, and the progress line and the run file
// (/scene/phases, @measured) name every phase.
//
// Adding a scene: a class deriving from Scene (its own .hpp/.cpp), an entry in world/scenes.hpp,
// a schedule() whose phases may be of zero length, never overlap, have distinct names and
// include the measured one (Schedule::check), and a test. Keys only it reads it declares
// itself (SceneKey below); the key table splices them in as <name>.<key>, tagged with it.
// A key of the shared table that is tagged with other scenes (a couette preparation key, a
// ring's omega) and that the scene reads too it names in `static constexpr std::array<const
// char*, n> shared_keys`; the key table adds the scene to each one's tags (a scene that reuses
// another's preparation accepts its keys without a line in the table).
// Besides `name` and `doc`, the class states `minimal_config`: the JSON of the fewest keys
// besides `scene` that make a valid config of it ("{}" when the defaults do), from which the
// tests build one run of every scene.
#pragma once
#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <type_traits>
#include <string_view>
#include <vector>

#include "base/detect.hpp"
#include "world/world.hpp"

namespace shearcell {

// The phase of a scene that shears: the measured one unless a scene names another.
inline constexpr const char* kShear = "shear";

// One phase of a run: simulated times in s, start <= end.
struct Phase {
  std::string name;
  double start = 0, end = 0;
};

struct Schedule {
  std::vector<Phase> phases;  // in time order, contiguous, from t = 0 to `end`
  double end = 0;             // simulated time at which the run ends
  double extent = 0;          // half side of a square centred on the axis that holds every particle
  std::string measured = kShear;  // the phase snapshot times count from (output.snapshots.*)

  // The phase named `name`; throws std::logic_error listing the phases when there is none.
  const Phase& phase(std::string_view name) const;
  double start_of(std::string_view name) const { return phase(name).start; }
  double measured_start() const { return start_of(measured); }
  // The phase time t falls in: the first whose end lies beyond t, the last from its end on.
  const Phase& phase_at(double t) const;
  // Throws std::logic_error when the phases are not as above (a scene's bug).
  void check() const;
};

// A number a scene owns, read as the key <scene name>.<key> (only with that scene) into
// Config::scene_numbers: its unit (SI, ASCII), default, lower bound and meaning. A scene
// declares them as `static constexpr std::array<SceneKey, n> keys` and reads them with
// Config::scene_number("<name>.<key>").
struct SceneKey {
  const char* key;
  const char* unit;
  double def;
  double lo;
  bool lo_open;  // lo < x (true) or lo <= x (false)
  const char* doc;
};

namespace scene_detail {
template <class S>
using keys_member = decltype(S::keys);
template <class S>
using shared_keys_member = decltype(S::shared_keys);
}  // namespace scene_detail

// S's own keys, as an array (empty if it declares none).
template <class S>
constexpr auto scene_keys() {
  if constexpr (detected_v<scene_detail::keys_member, S>) {
    return S::keys;
  } else {
    return std::array<SceneKey, 0>{};
  }
}

// The shared keys S reads besides the untagged ones (empty if it names none).
template <class S>
constexpr auto scene_shared_keys() {
  if constexpr (detected_v<scene_detail::shared_keys_member, S>) {
    return S::shared_keys;
  } else {
    return std::array<const char*, 0>{};
  }
}

// A kind of contact the scene can form, for the checks of every pair (t_c/dt, damping).
struct ContactPair {
  std::string name;  // "small-large", "small-wall", "particles[3]-wall"
  double m_eff;      // reduced mass (a ring or bump counts as infinitely heavy)
  std::string key;   // the key that sets the lighter partner's mass, named when the pair is refused
  bool report;       // listed in derived.pairs
  bool sets_dt;      // the contact can occur (its partners are present): dt resolves it
};

// Disks of a run at most: the neighbour tables index disks and bumps with 32-bit integers.
inline constexpr double kMaxDisks = 1.0e9;

class Scene {
 public:
  virtual ~Scene() = default;
  // Config-level, called while parsing (io/config.cpp):
  virtual bool walls_by_default() const = 0;
  virtual double snapshot_start_default() const = 0;  // s after the start of shear
  // Checks of keys the scene relies on (throws ConfigError naming the key).
  virtual void check(const Config& c) const = 0;
  // Derived values: disk counts, c.derived entries (n_disks, ...).
  virtual void derive(Config& c) const = 0;
  // Every kind of contact the scene can form, and the largest approach speed at the start.
  virtual std::vector<ContactPair> pairs(const Config& c) const = 0;
  virtual double impact_speed(const Config& c) const = 0;
  // The phase schedule and the region of a run, from the config alone and with bounded work
  // (validate range-checks the step count and the neighbour grid from it; build uses it).
  virtual Schedule schedule(const Config& c) const = 0;
  // Run-level:
  // Fills w.d, w.inner, w.outer, w.b from w.cfg and returns schedule(w.cfg).
  virtual Schedule build(World& w) const = 0;
  // The rings' motion at time t of the schedule.
  virtual void set_boundaries(World& w, const Schedule& s, double t) const = 0;
};

const Scene& scene_of(const Config& c);

// Shared by the scenes.
namespace scene_detail {
// Portable uniform in [0, 1): std::uniform_real_distribution is not specified bit for bit.
double uniform(std::uint64_t bits);
void set_mass(World& w, std::size_t i, double mass);
// Sets each ring's omega and angle at time t: turning at walls.*.omega from shear_start on
// (from t = 0 with protocol.rotate_in_preparation), at rest (angle 0) before.
void turn_rings(World& w, double shear_start, double t);
// Moves the bumps of a ring that moves at t or moved before (`was_moving_*`), and of both at t = 0.
void place_moving_bumps(World& w, bool was_moving_inner, bool was_moving_outer, double t);
bool ring_moving(const Ring& r);
// The outer ring at walls.outer.radius, radially at rest, both turning as turn_rings says;
// their bumps follow.
void rotate_rings(World& w, double shear_start, double t);
// Rings (the outer at outer_radius at t = 0), bumps and the per-disk constants every scene
// needs once the disks exist; places the rings at t = 0.
void finish_world(World& w, const Schedule& s, double outer_radius);
// Every species pair and species-wall (reported in derived.pairs), and species-bump when
// `bumps` (the wall's reduced mass; checked, not reported). With `present`, a pair sets dt
// when its species have the disks for it (count > 0; two of them for a pair of one species).
std::vector<ContactPair> species_pairs(const Config& c, bool bumps, bool present);
// Every disk's species index (species[k].count of each k), in an order drawn from rng: a
// Fisher-Yates shuffle with the portable uniform, so a seed gives the same cell everywhere.
std::vector<int> shuffled_species(const Config& c, std::mt19937_64& rng);
// How far a ring's bumps reach into the gap beyond its radius (0 for a smooth ring).
double inner_bump_reach(const Config& c);
double outer_bump_reach(const Config& c);
// protocol.shear_time from protocol.shear_revolutions of the faster ring when not given, or the
// revolutions from the time (throws ConfigError naming protocol.shear_time when no ring turns
// and no time is given). For the scenes that shear, from their derive().
void resolve_shear_time(Config& c);
// Reduced mass of a and b (b = 0: infinitely heavy).
inline double reduced(double a, double b) { return b == 0 ? a : a * b / (a + b); }
}  // namespace scene_detail

// Ring kinematics at time t (the scene's set_boundaries).
void set_rings(World& w, const Schedule& s, double t);
// Builds the scene of w.cfg.
Schedule build_scene(World& w);

}  // namespace shearcell
