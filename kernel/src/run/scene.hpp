// Scenes: the paper's Couette cell (triangular-lattice fill of an enlarged annulus,
// species in random order, random velocities) and explicit particle lists for
// verification runs.
#pragma once
#include <vector>

#include "run/world.hpp"

namespace shearcell {

struct Schedule {
  double compression_end = 0;  // simulated time when the outer ring reaches its radius
  double shear_start = 0;      // = end of relaxation
  double end = 0;
  double fill_radius = 0;      // outer radius of the enlarged fill annulus
};

// Fills w.d, w.inner, w.outer, w.b from w.cfg and returns the phase schedule.
Schedule build_scene(World& w);

// Ring kinematics at time t of the schedule (compression, relaxation, shear).
void set_rings(World& w, const Schedule& s, double t);

}  // namespace shearcell
