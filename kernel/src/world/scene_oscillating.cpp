#include "world/scene_oscillating.hpp"

#include <cmath>


namespace shearcell {

double OscillatingScene::angle(double omega, double period, double tau) {
  return omega * period / (2 * M_PI) * std::sin(2 * M_PI * tau / period);
}

double OscillatingScene::angular_velocity(double omega, double period, double tau) {
  return omega * std::cos(2 * M_PI * tau / period);
}

void OscillatingScene::check(const Config& c) const {
  couette_.check(c);
  if (c.inner.omega == 0 && c.outer.omega == 0)
    throw ConfigError("walls.inner.omega: both rings' amplitudes are 0, so nothing oscillates");
}

// The shear lasts cycles periods; couette's derive then resolves the rest (its revolutions are
// those of a ring turning steadily at the amplitude, which is what bounds the time step).
void OscillatingScene::derive(Config& c) const {
  c.shear_time = c.scene_number("oscillating.cycles") * c.scene_number("oscillating.period");
  couette_.derive(c);
}

// Couette's compression and relaxation, the rings at rest; from the start of shear each ring's
// angle and angular velocity are the oscillation's, and its bumps follow it.
void OscillatingScene::set_boundaries(World& w, const Schedule& s, double t) const {
  couette_.set_boundaries(w, s, t);
  const double tau = t - s.measured_start();
  if (tau < 0) return;
  const double period = w.cfg.scene_number("oscillating.period");
  int index = 0;
  for (Ring* r : {&w.inner, &w.outer}) {
    const double amplitude = r == &w.inner ? w.cfg.inner.omega : w.cfg.outer.omega;
    r->omega = angular_velocity(amplitude, period, tau);
    r->angle = angle(amplitude, period, tau);
    if (amplitude != 0) w.b.place(*r, index);
    ++index;
  }
}

}  // namespace shearcell
