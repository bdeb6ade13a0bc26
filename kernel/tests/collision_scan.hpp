// Head-on collisions over where the first touch falls within a step (test_accuracy.cpp,
// test_extremes.cpp). The paper's law switches the dashpot on at first touch (a jump from 0
// to gamma v) and off where the total force would attract, so an integrator's error is O(dt)
// with a sign set by those instants' phase within a step: one collision can land on a lucky
// phase. A scan runs kPhases collisions whose first touch falls at evenly spaced fractions
// of a step and reports the largest and the mean error against the exact solution of the
// law in use (model/derived.hpp).
#pragma once
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"
#include "io/config.hpp"
#include "model/derived.hpp"

namespace shearcell::testing {

inline constexpr int kPhases = 8;

struct ScanResult {
  double e_max = 0, t_max = 0, e_mean = 0, t_mean = 0;
  Collision exact{};
};

// Two disks (radii ai, aj, species si, sj) approaching at v0 each; `extra` is merged into the
// particles config (contact, numerics, species). Returns the measured (t_c, e_n).
inline std::pair<double, double> collide_at(double phase, const nlohmann::json& extra, double ai = kSmallRadius,
                                            double aj = kSmallRadius, int si = 0, int sj = 0, Collision* exact = nullptr) {
  const double v0 = 0.01;
  auto make = [&](double half_gap) {
    nlohmann::json cfg = particles_config({{-ai - half_gap, 0, v0, 0, 0, ai}, {aj + half_gap, 0, -v0, 0, 0, aj}},
                                          {{"tangential_law", "none"}}, 0.2);
    cfg["particles"][0]["species"] = si;
    cfg["particles"][1]["species"] = sj;
    cfg.merge_patch(extra);
    return cfg;
  };
  const double dt = parse_config(make(1e-3)).dt;
  Simulation sim(parse_config(make(v0 * (5 + phase) * dt)));  // first touch (5 + phase) dt
  World& w = sim.world();
  if (exact) {
    const double m = w.d.mass[0] * w.d.mass[1] / (w.d.mass[0] + w.d.mass[1]);
    *exact = exact_collision(w.cfg.laws, w.cfg.contact, m, 2 * v0);
  }
  sim.init();
  const ContactInterval c = contact_interval(sim, ai, aj, 200000);
  EXPECT_GT(c.t_out, 0) << "the disks never separated";
  return {c.duration(), (w.d.vx[1] - w.d.vx[0]) / (2 * v0)};
}

inline ScanResult scan(const nlohmann::json& extra, double ai = kSmallRadius, double aj = kSmallRadius, int si = 0,
                       int sj = 0) {
  ScanResult r;
  for (int p = 0; p < kPhases; ++p) {
    const auto [t_c, e_n] = collide_at(static_cast<double>(p) / kPhases, extra, ai, aj, si, sj, &r.exact);
    const double de = e_n / r.exact.e_n - 1, dt = t_c / r.exact.t_c - 1;
    r.e_max = std::max(r.e_max, std::abs(de));
    r.t_max = std::max(r.t_max, std::abs(dt));
    r.e_mean += de / kPhases;
    r.t_mean += dt / kPhases;
  }
  return r;
}

inline ScanResult scan(double tc_over_dt, const char* integrator, nlohmann::json contact = nlohmann::json::object()) {
  nlohmann::json extra = {{"numerics", {{"tc_over_dt", tc_over_dt}, {"integrator", integrator}}}};
  if (!contact.empty()) extra["contact"] = contact;
  return scan(extra);
}

}  // namespace shearcell::testing
