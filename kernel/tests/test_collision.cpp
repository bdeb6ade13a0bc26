// Two-disk head-on collision: measured restitution and contact time against the analytic
// solution of the normal law (derived.hpp), over the range of t_c/dt and e_n.
#include <gtest/gtest.h>

#include <cmath>

#include "io/config.hpp"
#include "model/derived.hpp"
#include "helpers.hpp"

using namespace shearcell;
using namespace shearcell::testing;

namespace {

struct Measured {
  double t_c, e_n;
  Collision exact;
};

Measured collide(double e_n, double tc_over_dt, const char* law = "paper", const char* integrator = "verlet") {
  const double v0 = 0.01, gap = 2e-4;
  const nlohmann::json contact = {{"e_n", e_n}, {"normal_law", law}, {"tangential_law", "none"}};
  nlohmann::json cfg = particles_config({{-kSmallRadius - gap, 0, v0}, {kSmallRadius + gap, 0, -v0}}, contact, 0.1);
  cfg["numerics"] = {{"tc_over_dt", tc_over_dt}, {"integrator", integrator}};
  Simulation sim(parse_config(cfg));
  World& w = sim.world();
  sim.init();
  const ContactInterval contact_time = contact_interval(sim, kSmallRadius, kSmallRadius, 200000);
  EXPECT_GT(contact_time.t_out, 0) << "the disks never separated";
  const double v_after = w.d.vx[1] - w.d.vx[0];  // no force after separation: half-step = full-step
  const Config& c = w.cfg;
  return {contact_time.duration(), v_after / (2 * v0), exact_collision(c.laws, c.contact, kSmallMass / 2, 2 * v0)};
}

void expect_collision(double e_n, double tc_over_dt, double tol_e, double tol_t, const char* law = "paper") {
  const Measured m = collide(e_n, tc_over_dt, law);
  const double err_e = std::abs(m.e_n / m.exact.e_n - 1), err_t = std::abs(m.t_c / m.exact.t_c - 1);
  EXPECT_LT(err_e, tol_e) << "e_n = " << e_n << ", t_c/dt = " << tc_over_dt << ": measured e_n " << m.e_n
                          << " vs analytic " << m.exact.e_n << " (relative error " << err_e << ")";
  EXPECT_LT(err_t, tol_t) << "e_n = " << e_n << ", t_c/dt = " << tc_over_dt << ": measured t_c " << m.t_c
                          << " vs analytic " << m.exact.t_c << " (relative error " << err_t << ")";
  ::testing::Test::RecordProperty("e_n_" + std::to_string(e_n) + "_tc_dt_" + std::to_string(tc_over_dt),
                 "err_e=" + std::to_string(err_e) + " err_t=" + std::to_string(err_t));
}

}  // namespace

TEST(HeadOn, PaperTimeStepMatchesAnalyticForRestitution03) { expect_collision(0.3, 60, 0.01, 0.02); }
TEST(HeadOn, PaperTimeStepMatchesAnalyticForRestitution09) { expect_collision(0.9, 60, 0.01, 0.02); }
// The clamp law switches the force off discontinuously where k delta + gamma v_n crosses
// zero; where that falls within a step sets an O(dt) error (measured 1.5% in e_n here).
TEST(HeadOn, ClampLawMatchesItsAnalyticSolution) { expect_collision(0.3, 60, 0.02, 0.02, "clamp"); }

// Extremes: the tolerances are the errors measured here, rounded up; they document how the
// accuracy degrades, and fail if it gets worse. The paper's law is discontinuous at contact
// start (the dashpot jumps to gamma v) and where it drops the dashpot, so the error is
// O(dt) with a sign set by where those instants fall within a step: it does not shrink
// monotonically (measured e_n error: +7.5% at t_c/dt = 10, +0.5% at 60, -0.7% at 200,
// -0.02% at 1000).
TEST(HeadOn, CoarseStepTcOverDt10) { expect_collision(0.3, 10, 0.08, 0.02); }
TEST(HeadOn, FineStepTcOverDt200) { expect_collision(0.3, 200, 0.01, 0.002); }
TEST(HeadOn, NearlyPlasticRestitution001) { expect_collision(0.01, 60, 0.03, 0.02); }
TEST(HeadOn, NearlyElasticRestitution099) { expect_collision(0.99, 60, 0.002, 0.02); }

TEST(HeadOn, AnalyticSolutionReducesToTheOscillatorWithoutDamping) {
  ContactParams p;
  p.k_n = 352.1;
  p.gamma_n = 0;
  const Collision a = LinearSpring::exact<PaperDashpot>(p, 1e-4, 0.01);
  EXPECT_NEAR(a.t_c, M_PI * std::sqrt(1e-4 / 352.1), 1e-15);
  EXPECT_DOUBLE_EQ(a.e_n, 1.0);
}

TEST(HeadOn, TableTwoParametersGiveThePapersNumbers) {
  // k_n = 352.1 N/m, gamma_n = 0.19 kg/s, two small disks with m = G/g.
  const Collision lin = LinearSpring::oscillator(352.1, 0.19, kSmallMass / 2);
  EXPECT_NEAR(lin.t_c, 2.45e-3, 0.01e-3);
  EXPECT_NEAR(lin.e_n, 0.28, 0.005);
  ContactParams p;
  EXPECT_NEAR(LinearSpring::gamma_for<PaperDashpot>(p, lin.e_n, kSmallMass / 2, 0.02), 0.19, 1e-12);
}

// Every integrator against the same analytic collision. Measured at t_c/dt = 60, e_n = 0.3:
// Verlet +0.5% in e_n, +0.25% in t_c; Gear +0.6%, +0.2%; symplectic Euler +1.1%, -1.0%.
// Without damping (e_n = 1) all three give the oscillator's half period.
TEST(HeadOn, EveryIntegratorMatchesTheAnalyticCollision) {
  for (const char* integ : {"verlet", "gear", "euler"}) {
    const Measured m = collide(0.3, 60, "paper", integ);
    EXPECT_NEAR(m.e_n / m.exact.e_n, 1.0, 0.015) << integ << ": e_n " << m.e_n << " vs " << m.exact.e_n;
    EXPECT_NEAR(m.t_c / m.exact.t_c, 1.0, 0.015) << integ << ": t_c " << m.t_c << " vs " << m.exact.t_c;
    const Measured el = collide(1.0, 60, "paper", integ);
    EXPECT_NEAR(el.e_n, 1.0, 0.002) << integ << " elastic";
    EXPECT_NEAR(el.t_c / el.exact.t_c, 1.0, 0.01) << integ << " elastic";
  }
}
