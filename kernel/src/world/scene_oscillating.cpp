#include "world/scene_oscillating.hpp"

#include <cmath>
#include <string>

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

// Couette's compression and relaxation, the rings at rest; from the start of shear the outer ring
// at its radius and each ring on its strain path, its bumps placed once a step as couette's are.
void OscillatingScene::set_boundaries(World& w, const Schedule& s, double t) const {
  const double tau = t - s.measured_start();
  if (tau < 0) {
    couette_.set_boundaries(w, s, t);
    return;
  }
  static const std::string kPeriod = std::string(name) + ".period";  // no string built per step
  const double period = w.cfg.scene_number(kPeriod);
  const bool was_moving_in = scene_detail::ring_moving(w.inner), was_moving_out = scene_detail::ring_moving(w.outer);
  w.outer.radius = w.cfg.outer.radius;
  w.outer.radial_speed = 0;
  w.inner.omega = angular_velocity(w.cfg.inner.omega, period, tau);
  w.inner.angle = angle(w.cfg.inner.omega, period, tau);
  w.outer.omega = angular_velocity(w.cfg.outer.omega, period, tau);
  w.outer.angle = angle(w.cfg.outer.omega, period, tau);
  scene_detail::place_moving_bumps(w, was_moving_in, was_moving_out, t);
}

}  // namespace shearcell
