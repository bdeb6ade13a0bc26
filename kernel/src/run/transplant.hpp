// Starting a run from the disks of another instant: a state taken from a running
// simulation (the bench's cases: one prepared state, several models) or from a snapshot
// of an H5MD file (`shearcell export --forces`). The run must be built from a config with
// the same disks (same species list, counts and seed give the same radii and masses).
#pragma once
#include <stdexcept>
#include <vector>

#include "numerics/integrators.hpp"
#include "run/simulation.hpp"

namespace shearcell {

// Disk positions with full-step velocities and spins (what a snapshot holds).
struct DiskState {
  std::vector<double> x, y, vx, vy, w;
  long step = 0;
};

// The state of a run at its current instant (after a completed step).
inline DiskState capture(Simulation& sim) {
  const World& W = sim.world();
  const Disks& d = W.d;
  DiskState s{d.x, d.y, d.vx, d.vy, d.w, W.step};
  if (W.cfg.integrator == index_of<VerletIntegrator>(Integrators{})) {  // half-step velocities -> full step
    for (std::size_t i = 0; i < d.n; ++i) {
      s.vx[i] = d.vx[i] + 0.5 * W.dt * d.fx[i] * d.inv_mass[i];
      s.vy[i] = d.vy[i] + 0.5 * W.dt * d.fy[i] * d.inv_mass[i];
      s.w[i] = d.w[i] + 0.5 * W.dt * d.tq[i] * d.inv_inertia[i];
    }
  }
  return s;
}

// Puts `s` into a freshly constructed run and starts it there: the rings are placed for the
// state's instant (keep_clock) or for t = 0, the neighbour table is built and the forces of
// that instant computed (into w.d.fx, fy, tq) with the state's velocities.
inline void transplant(const DiskState& s, Simulation& sim, bool keep_clock) {
  World& W = sim.world();
  Disks& d = W.d;
  if (d.n != s.x.size())
    throw std::runtime_error("the state has " + std::to_string(s.x.size()) + " disks, the run " +
                             std::to_string(d.n));
  d.x = s.x;
  d.y = s.y;
  d.vx = s.vx;
  d.vy = s.vy;
  d.w = s.w;
  if (keep_clock) {
    W.step = s.step;
    W.t = static_cast<double>(s.step) * W.dt;
  }
  sim.init();
}

}  // namespace shearcell
