#include "model/walls.hpp"

#include <cmath>

namespace shearcell {

Ring make_ring(const RingConfig& rc, bool inner, double initial_radius) {
  Ring r;
  r.radius = r.start_radius = initial_radius;
  r.inner = inner;
  r.bump_radius = rc.bump_radius;
  r.bump_offset = rc.bump_offset;
  if (rc.bump_radius > 0) {
    // Spacing is arc length on the final ring; the count stays fixed while the ring moves.
    const double centre = rc.radius + rc.bump_offset;
    const int count = static_cast<int>(std::floor(2 * M_PI * centre / rc.bump_spacing));
    for (int k = 0; k < count; ++k) r.bump_angle0.push_back(2 * M_PI * k / count);
  }
  return r;
}

void Bumps::init(const Ring& inner, const Ring& outer) {
  n_inner = inner.bump_angle0.size();
  n = n_inner + outer.bump_angle0.size();
  for (auto* v : {&x, &y, &vx, &vy, &w, &radius, &cos0, &sin0}) v->assign(n, 0.0);
  std::size_t k = 0;
  for (const Ring* r : {&inner, &outer})
    for (double a0 : r->bump_angle0) {
      cos0[k] = std::cos(a0);
      sin0[k] = std::sin(a0);
      radius[k] = r->bump_radius;
      ++k;
    }
  place(inner, 0);
  place(outer, 1);
}

void Bumps::place(const Ring& r, int which) {
  const std::size_t lo = which == 0 ? 0 : n_inner, hi = which == 0 ? n_inner : n;
  const double rc = r.radius + r.bump_offset, c = std::cos(r.angle), s = std::sin(r.angle);
  const double om = r.omega, vr = r.radial_speed;
  for (std::size_t k = lo; k < hi; ++k) {
    const double ux = cos0[k] * c - sin0[k] * s, uy = sin0[k] * c + cos0[k] * s;
    x[k] = rc * ux;
    y[k] = rc * uy;
    vx[k] = -om * rc * uy + vr * ux;
    vy[k] = om * rc * ux + vr * uy;
    w[k] = om;
  }
}

}  // namespace shearcell
