#include "model/derived.hpp"

#include <cmath>

namespace shearcell {

Collision linear_oscillator(double k, double g, double m) {
  const double eta = g / (2 * m);
  const double w = std::sqrt(k / m - eta * eta);
  const double tc = M_PI / w;
  return {tc, std::exp(-eta * tc)};
}

double gamma_for_restitution(double k, double e, double m) {
  const double l = std::log(e);
  // eta t_c = -ln e with t_c = pi / sqrt(w0^2 - eta^2)  =>  eta = -ln e w0 / sqrt(pi^2 + ln^2 e)
  const double eta = -l * std::sqrt(k / m) / std::sqrt(M_PI * M_PI + l * l);
  return 2 * m * eta;
}

// Overlap x(t) = (v0/w) e^{-eta t} sin(w t) while the damped law holds; the force
// k x + g x' turns zero at w t1 = pi - atan(2 eta w / (w^2 - eta^2)) (the phase where
// x'/x = -k/g). After t1: Paper law -> undamped spring until x = 0; Clamp -> free flight.
Collision head_on(NormalLaw law, double k, double g, double m) {
  if (g == 0) return linear_oscillator(k, 0, m);
  const double eta = g / (2 * m);
  const double w0 = std::sqrt(k / m);
  const double w = std::sqrt(w0 * w0 - eta * eta);
  const double v0 = 1.0;
  // f = m[(w0^2 - 2 eta^2) sin(wt) + 2 eta w cos(wt)] e^{-eta t} v0/w ; zero at tan(wt) = -2 eta w / (w0^2 - 2 eta^2)
  const double phase = M_PI - std::atan2(2 * eta * w, w0 * w0 - 2 * eta * eta);
  const double t1 = phase / w;
  const double x1 = v0 / w * std::exp(-eta * t1) * std::sin(w * t1);
  const double xd1 = v0 * std::exp(-eta * t1) * (std::cos(w * t1) - eta / w * std::sin(w * t1));
  if (law == NormalLaw::Clamp) {
    return {t1 + x1 / -xd1, -xd1 / v0};
  }
  // Undamped: x = A cos(w0 (t - t1)) + B sin(w0 (t - t1)), A = x1, B = xd1 / w0 (< 0).
  const double amp = std::sqrt(x1 * x1 + xd1 * xd1 / (w0 * w0));
  const double vout = amp * w0;
  const double t2 = std::atan2(x1, -xd1 / w0) / w0;  // time from t1 until x = 0
  return {t1 + t2, vout / v0};
}

}  // namespace shearcell
