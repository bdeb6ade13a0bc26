// The Hertzian normal spring f = k_n delta^(3/2) (model/laws/elastic_hertz.hpp), against
// the analytic undamped collision: energy gives the largest overlap
// delta_max = (5 m v^2 / 4 k_n)^(2/5), and t_c = 2 (delta_max / v) int_0^1 (1 - s^(5/2))^(-1/2) ds
// with the integral = (2/5) B(2/5, 1/2); e_n = 1. In the textbook form (k_n = 4/3 E* sqrt(R*))
// t_c = 2.868 (m^2 / (R* E*^2 v))^(1/5). Damped, against its exact (numerical) head-on solution.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"
#include "io/config.hpp"
#include "model/derived.hpp"

using namespace shearcell;
using namespace shearcell::testing;

namespace {

constexpr double kHertz = 3.5e4;  // N m-3/2: t_c ~ 2 ms at 2 cm/s, like Table II's linear law

struct Measured {
  double t_c, e_n;
  Config cfg;
};

// Two small disks head-on at +-v0; contact start and end interpolated within the step.
Measured collide(double v0, nlohmann::json contact, double tc_over_dt = 60) {
  contact["elastic_law"] = "hertz";
  contact["k_n"] = kHertz;
  contact["tangential_law"] = "none";
  const double gap = 2e-4;
  nlohmann::json cfg = particles_config({{-kSmallRadius - gap, 0, v0}, {kSmallRadius + gap, 0, -v0}}, contact, 0.2);
  cfg["numerics"] = {{"tc_over_dt", tc_over_dt}};
  Simulation sim(parse_config(cfg));
  World& w = sim.world();
  sim.init();
  const ContactInterval c = contact_interval(sim, kSmallRadius, kSmallRadius, 400000);
  EXPECT_GT(c.t_out, 0) << "the disks never separated";
  return {c.duration(), (w.d.vx[1] - w.d.vx[0]) / (2 * v0), w.cfg};
}

double analytic_tc(double m, double v) {
  const double delta_max = std::pow(1.25 * m * v * v / kHertz, 0.4);
  return 2 * delta_max / v * 0.4 * std::beta(0.4, 0.5);
}

}  // namespace

TEST(Hertz, FormulaIsTheUndampedHertzTime) {
  ContactParams p;
  p.k_n = kHertz;
  p.gamma_n = 0;
  const double m = kSmallMass / 2;
  for (double v : {0.002, 0.02, 0.2}) {
    const Collision f = HertzSpring::formula(p, m, v);
    EXPECT_NEAR(f.t_c / analytic_tc(m, v), 1.0, 1e-12) << v;
    EXPECT_EQ(f.e_n, 1.0);
    // the textbook constant, with E* sqrt(R*) = 3 k_n / 4 (R* cancels)
    const double textbook = 2.868 * std::pow(m * m / (std::pow(0.75 * kHertz, 2) * v), 0.2);
    EXPECT_NEAR(f.t_c / textbook, 1.0, 2e-4) << v;
    // and the numerical solver of the same equation agrees to its accuracy
    const Collision n = numeric_head_on<HertzSpring, PaperDashpot>(p, m, v, f.t_c);
    EXPECT_NEAR(n.t_c / f.t_c, 1.0, 1e-9) << v;
    EXPECT_NEAR(n.e_n, 1.0, 1e-9) << v;
  }
}

// The kernel's collision: elastic, lasting the Hertz time at each speed (t_c ~ v^(-1/5)).
TEST(Hertz, UndampedCollisionLastsTheHertzTimeAndIsElastic) {
  for (double v0 : {0.005, 0.01, 0.04}) {
    const Measured m = collide(v0, {{"gamma_n", 0.0}});
    const double tc = analytic_tc(kSmallMass / 2, 2 * v0);
    EXPECT_NEAR(m.t_c / tc, 1.0, 3e-3) << "v0 = " << v0 << ": t_c " << m.t_c << " vs Hertz " << tc;
    EXPECT_NEAR(m.e_n, 1.0, 1e-3) << "v0 = " << v0;
    // validate derives dt from the same time at the scene's impact speed (2 v0).
    EXPECT_NEAR(m.cfg.dt * 60 / tc, 1.0, 1e-12);
  }
}

// Damped: the kernel against the exact solution, and e_n -> gamma_n hits the wanted e_n.
TEST(Hertz, DampedCollisionMatchesItsExactSolution) {
  for (const char* rule : {"paper", "clamp"}) {
    const Measured m = collide(0.01, {{"e_n", 0.5}, {"normal_law", rule}}, 100);
    const Collision ex = exact_collision(m.cfg.laws, m.cfg.contact, kSmallMass / 2, 0.02);
    EXPECT_NEAR(ex.e_n, 0.5, 1e-6) << rule << ": gamma_n from e_n";
    EXPECT_NEAR(m.e_n / ex.e_n, 1.0, 0.01) << rule << ": e_n " << m.e_n << " vs exact " << ex.e_n;
    EXPECT_NEAR(m.t_c / ex.t_c, 1.0, 0.01) << rule << ": t_c " << m.t_c << " vs exact " << ex.t_c;
  }
}

// The elastic energy the kernel reports is the Hertz potential (2/5) k_n delta^(5/2): with
// it, kinetic plus elastic energy is conserved through an undamped collision.
TEST(Hertz, KineticPlusElasticEnergyIsConserved) {
  nlohmann::json contact = {{"elastic_law", "hertz"}, {"k_n", kHertz}, {"gamma_n", 0.0}, {"tangential_law", "none"}};
  nlohmann::json cfg = particles_config({{-kSmallRadius, 0, 0.01}, {kSmallRadius, 0, -0.01}}, contact, 0.2);
  cfg["numerics"] = {{"tc_over_dt", 200}};
  Simulation sim(parse_config(cfg));
  sim.init();
  const ObservableRow r0 = sim.observe();
  const double e0 = r0[0] + r0[2];
  double max_elastic = 0;
  for (int k = 0; k < 400; ++k) {
    const ObservableRow r = sim.observe();
    const double e = r[0] + r[2];
    EXPECT_NEAR(e / e0, 1.0, 1e-4) << "step " << k;
    max_elastic = std::max(max_elastic, r[2]);  // columns: kObservableNames
  }
  EXPECT_GT(max_elastic, 0.9 * e0) << "the collision should store nearly all the energy at its turning point";
}
