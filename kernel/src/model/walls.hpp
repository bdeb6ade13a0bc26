// The two rings of the Couette cell: smooth cylinders with glued bumps (Fig. 2b). A ring
// has prescribed motion (rotation, and radial motion of the outer ring during compression);
// its bumps are particles of infinite mass whose positions follow from the ring's angle.
#pragma once
#include <vector>

namespace shearcell {

// A ring's parameters (keys walls.inner.*, walls.outer.*).
struct RingConfig {
  double radius;
  double omega;
  double bump_radius = 1e-3;
  double bump_spacing = 5e-3;
  double bump_offset = 0.0;
};

struct Ring {
  double radius = 0;      // current radius of the smooth cylinder
  double start_radius = 0;  // its radius at t = 0 (a scene that moves the ring starts it there)
  double radial_speed = 0;
  double angle = 0;       // rotation since t = 0
  double omega = 0;       // current angular velocity
  double bump_radius = 0, bump_offset = 0;
  std::vector<double> bump_angle0;
  bool inner = true;      // disks live outside an inner ring, inside an outer one
};

// Bumps of both rings in one array set (inner ring's first), refreshed from the rings.
struct Bumps {
  std::size_t n = 0, n_inner = 0;
  std::vector<double> x, y, vx, vy, w, radius;
  std::vector<double> cos0, sin0;  // bump direction at ring angle 0
  void init(const Ring& inner, const Ring& outer);
  // Moves the bumps of one ring (0 inner, 1 outer) to the ring's current state; a ring at
  // rest is skipped by the caller. One rotation per ring, no trig per bump.
  void place(const Ring& ring, int which);
};

Ring make_ring(const RingConfig& rc, bool inner, double initial_radius);

}  // namespace shearcell
