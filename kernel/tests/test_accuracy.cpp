// Accuracy of each integrator on the head-on collision, over where the contact starts within
// a step. The paper's law switches the dashpot on at first touch (a jump from 0 to gamma v)
// and off where the total force would attract, so the error of every integrator is O(dt)
// with a sign set by those instants' phase within a step: one collision can land on a lucky
// phase. Each case here runs kPhases collisions whose first touch falls at evenly spaced
// fractions of a step and takes the largest error (docs/accuracy.md; the workflow's
// `tradeoff` target measures the same over the whole sweep).
#include <gtest/gtest.h>

#include <cmath>

#include "model/derived.hpp"
#include "helpers.hpp"

using namespace shearcell;
using namespace shearcell::testing;

namespace {

constexpr int kPhases = 8;

struct Errors {
  double e_max = 0, t_max = 0, e_mean = 0;
};

// One head-on collision whose first touch falls `phase` (in [0, 1)) of a step after step 5.
std::pair<double, double> collide_at(double phase, double tc_over_dt, const char* integrator, nlohmann::json contact) {
  const double v0 = 0.01;
  nlohmann::json probe = particles_config({{-kSmallRadius - 1e-3, 0, v0}, {kSmallRadius + 1e-3, 0, -v0}}, contact, 0.1);
  probe["numerics"] = {{"tc_over_dt", tc_over_dt}, {"integrator", integrator}};
  const double dt = parse_config(probe).dt;
  const double half_gap = v0 * (5 + phase) * dt;  // closed at 2 v0
  nlohmann::json cfg = particles_config({{-kSmallRadius - half_gap, 0, v0}, {kSmallRadius + half_gap, 0, -v0}}, contact, 0.1);
  cfg["numerics"] = probe["numerics"];
  Simulation sim(parse_config(cfg));
  World& w = sim.world();
  sim.init();
  auto overlap = [&] { return 2 * kSmallRadius - std::hypot(w.d.x[1] - w.d.x[0], w.d.y[1] - w.d.y[0]); };
  double prev = overlap(), t_in = -1, t_out = -1;
  for (long k = 0; k < 100000 && t_out < 0; ++k) {
    const double t0 = w.t;
    sim.advance(1);
    const double now = overlap();
    if (prev <= 0 && now > 0) t_in = t0 + w.dt * (-prev) / (now - prev);
    if (prev > 0 && now <= 0 && t_in >= 0) t_out = t0 + w.dt * prev / (prev - now);
    prev = now;
  }
  EXPECT_GT(t_out, 0) << "the disks never separated";
  return {t_out - t_in, (w.d.vx[1] - w.d.vx[0]) / (2 * v0)};
}

Errors scan(double tc_over_dt, const char* integrator, nlohmann::json contact = {{"tangential_law", "none"}}) {
  nlohmann::json probe = particles_config({{-1, 0}, {1, 0}}, contact, 0.1);
  const Config c = parse_config(probe);
  const Collision exact = head_on(c.normal_law, c.law.k_n, c.law.gamma_n, kSmallMass / 2);
  Errors e;
  for (int p = 0; p < kPhases; ++p) {
    const auto [t_c, e_n] = collide_at(static_cast<double>(p) / kPhases, tc_over_dt, integrator, contact);
    const double de = e_n / exact.e_n - 1, dt = t_c / exact.t_c - 1;
    e.e_max = std::max(e.e_max, std::abs(de));
    e.t_max = std::max(e.t_max, std::abs(dt));
    e.e_mean += de / kPhases;
  }
  return e;
}

}  // namespace

// Gear's corrector must use the 5-value constants (19/90, 3/4, 1, 1/2, 1/12; 19/90 rather
// than 19/120 because the dashpot and friction depend on velocity). The 6-value set
// (3/16, 251/360, 1, 11/18, 1/6) applied to the 5-value predictor, as before this test, gave
// e_n 31% high at t_c/dt = 20 and 66% high at 10 (a dissipative contact returning more
// energy than a correct one, e_n > 1 at t_c/dt <= 8). Measured with the right constants:
// 3.3% at 20, 2.3% at 60.
TEST(IntegratorAccuracy, GearMatchesTheExactCollisionAtTcOverDt20) {
  const Errors e = scan(20, "gear");
  EXPECT_LT(e.e_max, 0.05) << "largest e_n error over " << kPhases << " contact phases";
  EXPECT_LT(e.t_max, 0.015) << "largest t_c error";
}

// At the paper's t_c/dt = 60 every integrator is within 2.5% in e_n over all phases
// (measured: Verlet 2.4%, Gear 2.3%, Euler 2.1%); t_c within 0.4% (Verlet, Gear) and 1.3%
// (Euler, first order in the velocities).
TEST(IntegratorAccuracy, EveryIntegratorAtThePapersStepOverAllPhases) {
  for (const char* integ : {"verlet", "gear", "euler"}) {
    const Errors e = scan(60, integ);
    EXPECT_LT(e.e_max, 0.03) << integ;
    EXPECT_LT(e.t_max, std::string(integ) == "euler" ? 0.015 : 0.005) << integ;
  }
}

// The error is first order in dt: at t_c/dt = 200 the largest e_n error is a third or less
// of that at 60 (measured 0.86% vs 2.4% for Verlet), and its mean over phases (the bias a
// packing, whose contacts start at random phases, sees) is smaller still.
TEST(IntegratorAccuracy, ErrorShrinksWithTheStep) {
  for (const char* integ : {"verlet", "gear", "euler"}) {
    const Errors coarse = scan(60, integ), fine = scan(200, integ);
    EXPECT_LT(fine.e_max, 0.45 * coarse.e_max) << integ;
    EXPECT_LT(fine.e_max, 0.01) << integ;
    EXPECT_LT(std::abs(fine.e_mean), 0.004) << integ;
  }
}
