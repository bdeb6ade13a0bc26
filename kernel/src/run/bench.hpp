// `shearcell bench`: named cases, each timing steps of one model on one state, in ns per
// particle-step (thread CPU time). The reference case, `sheared`, is the reference cell
// (2911 disks, Table II, mu_bottom = 2e-5) compressed, relaxed and sheared for `warm`
// seconds; most other cases switch one model option on that same state (its disks copied
// into a run built with the case's config), so their differences are the cost of the option.
// `shearcell bench --list` names them; docs/speed.md has the table.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shearcell {

struct BenchResult {
  double ns_per_particle_step;
  double contacts_per_disk;
  long rebuilds;
  long steps;
  std::size_t disks;
  double search_ns = 0;  // the floor case: ns per particle-step of the neighbour search, left out
};

struct BenchCase {
  std::string name, what;
  nlohmann::json patch;      // merged (RFC 7386) over the base config
  bool own_state = false;    // prepares its own state (`warm` s after the start of shear)
  double warm = 1.0;         // own_state only
  bool particles = false;    // the same disks as a `particles` scene
  bool smooth_walls = false; // the rings without bumps, at the bumps' tips
  long snapshot_every = 0;   // a recorded snapshot every this many steps (0: none)
  double steps_factor = 1;   // times the --steps of the run
  bool wall_time = false;    // timed by the wall clock (a run on several threads), not thread CPU time
  bool floor = false;        // the essential step alone (Stepper::floor_steps), the search's time left out
};

nlohmann::json bench_config();
const std::vector<BenchCase>& bench_cases();

struct BenchOptions {
  nlohmann::json base = bench_config();  // --config replaces it
  double warm = 1.0;                     // seconds of shear before timing (reference state)
  long steps = 40000;                    // timed steps per case and repeat
  int repeat = 1;                        // rounds over the cases (alternating); min is reported
  bool verbose = true;
  // --state RUN.h5 [--frame N]: the reference state is snapshot N of a run (its config,
  // output switched off) instead of a prepared one.
  std::string state_path;
  long state_frame = -1;
};

struct BenchRow {
  std::string name, what;
  std::vector<double> ns;  // one per repeat
  BenchResult last;
};

// Runs the named cases (in the given order) round-robin `repeat` times.
std::vector<BenchRow> run_bench_cases(const std::vector<std::string>& names, const BenchOptions& o);

// Each case's minimum over the floor case's minimum, for the cases run with `floor`: the
// kernel's overhead over its own essential step. Empty without a floor row.
std::vector<std::pair<std::string, double>> overheads_over_floor(const std::vector<BenchRow>& rows);

}  // namespace shearcell
