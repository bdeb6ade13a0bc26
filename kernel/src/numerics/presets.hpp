// Named numerical settings, the values of numerics.preset. Each was measured by the trade-off
// sweep (`snakemake --cores all tradeoff`; docs/accuracy.md "Presets" has the error and cost
// behind each). This table is the only place they are written: the generated schema carries
// it (x-presets of numerics.preset) and the workflow's `preset:` reads it from there.
#pragma once
#include <string>

#include "model/table_ii.hpp"

namespace shearcell {

struct Preset {
  const char* name;
  const char* doc;
  const char* integrator;  // a name of numerics.integrator
  double tc_over_dt;
};

inline constexpr Preset kPresets[] = {
    // the cheapest setting whose reference-cell profiles stay inside the seed-to-seed spread;
    // Euler at 10 is inside too at the same cost per step, with a contact time 3.5 times as far off
    {"fast", "velocity Verlet at t_c/dt = 10: reference-cell profiles inside the seed noise, 4x cheaper than paper",
     "verlet", 10.0},
    {"paper", "velocity Verlet at t_c/dt = 60, Table II", table_ii::kIntegrator, table_ii::kTcOverDt},
    {"converged", "velocity Verlet at t_c/dt = 200, the trade-off sweep's reference", "verlet", 200.0},
};

// nullptr for an unknown name (the key's choices have refused it before anything asks).
inline const Preset* find_preset(const std::string& name) {
  for (const Preset& p : kPresets)
    if (name == p.name) return &p;
  return nullptr;
}

}  // namespace shearcell
