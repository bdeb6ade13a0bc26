// Particle state as structure of arrays: the force and integration loops stream through
// contiguous doubles, which the compiler vectorises.
#pragma once
#include <cstdint>
#include <vector>

namespace shearcell {

struct Disks {
  std::size_t n = 0;
  std::vector<double> x, y, vx, vy, w;  // position, velocity, spin (counter-clockwise)
  // The velocities the forces see. Verlet stores half-step velocities in vx, vy, w and
  // predicts these to full step, so that damping and friction do not lag by dt/2; the
  // other integrators keep them equal to vx, vy, w.
  std::vector<double> ux, uy, uw;
  std::vector<double> fx, fy, tq;       // force and torque of the current step
  std::vector<double> radius, mass, inv_mass, inv_inertia, weight;
  std::vector<std::int32_t> species;

  void resize(std::size_t count) {
    n = count;
    for (auto* v : {&x, &y, &vx, &vy, &w, &ux, &uy, &uw, &fx, &fy, &tq, &radius, &mass, &inv_mass, &inv_inertia, &weight})
      v->assign(count, 0.0);
    species.assign(count, 0);
  }
};

}  // namespace shearcell
