// The contact law alone, against its equations (contact_law.hpp).
#include <gtest/gtest.h>

#include <random>

#include "model/contact_law.hpp"

using namespace shearcell;

namespace {
using PaperLinear = Law<LinearSpring, PaperDashpot, NoTangential>;
using ClampLinear = Law<LinearSpring, ClampDashpot, NoTangential>;
}  // namespace

TEST(NormalLaw, SpringPlusDashpotWhileRepulsive) {
  ContactParams p;
  EXPECT_DOUBLE_EQ(normal_force<PaperLinear>(p, 1e-4, 0.01), p.k_n * 1e-4 + p.gamma_n * 0.01);
}

TEST(NormalLaw, PaperDropsDissipationWhenTheSumWouldAttract) {
  ContactParams p;
  const double delta = 1e-5, vn = -0.1;  // separating fast: k delta + gamma vn < 0
  ASSERT_LT(p.k_n * delta + p.gamma_n * vn, 0);
  EXPECT_DOUBLE_EQ(normal_force<PaperLinear>(p, delta, vn), p.k_n * delta);
  EXPECT_DOUBLE_EQ(normal_force<ClampLinear>(p, delta, vn), 0.0);
}

TEST(TangentialLaw, RegularizedIsViscousBelowTheCoulombLimit) {
  ContactParams p;
  double xi = 0;
  EXPECT_DOUBLE_EQ(RegularizedFriction::force(p, 0.44, 1.0, 0.1, xi, 1e-5), -p.of<RegularizedFriction>().gamma_t * 0.1);
  EXPECT_DOUBLE_EQ(RegularizedFriction::force(p, 0.44, 0.01, 0.1, xi, 1e-5), -0.44 * 0.01);
  EXPECT_DOUBLE_EQ(RegularizedFriction::force(p, 0.44, 0.01, -0.1, xi, 1e-5), 0.44 * 0.01);
}

TEST(TangentialLaw, CoulombOpposesSlidingWithFullStrength) {
  ContactParams p;
  double xi = 0;
  EXPECT_DOUBLE_EQ(CoulombFriction::force(p, 0.5, 2.0, 1e-9, xi, 1e-5), -1.0);
  EXPECT_DOUBLE_EQ(CoulombFriction::force(p, 0.5, 2.0, -3.0, xi, 1e-5), 1.0);
  EXPECT_DOUBLE_EQ(CoulombFriction::force(p, 0.5, 2.0, 0.0, xi, 1e-5), 0.0);
}

TEST(TangentialLaw, SpringIntegratesTheSlipAndIsDraggedAtTheLimit) {
  ContactParams p;
  p.of<TangentialSpring>().k_t = 100;
  double xi = 0;
  const double f1 = TangentialSpring::force(p, 0.5, 1.0, 0.1, xi, 1e-3);
  EXPECT_DOUBLE_EQ(xi, 1e-4);
  EXPECT_DOUBLE_EQ(f1, -100 * 1e-4);
  // Far past the Coulomb limit: force capped, spring kept at mu fn / k_t, not cut to zero.
  const double f2 = TangentialSpring::force(p, 0.5, 1.0, 100.0, xi, 1e-3);
  EXPECT_DOUBLE_EQ(f2, -0.5);
  EXPECT_DOUBLE_EQ(xi, 0.5 / 100);
  // Reversing the slip unloads the dragged spring from the limit.
  const double f3 = TangentialSpring::force(p, 0.5, 1.0, -1.0, xi, 1e-3);
  EXPECT_NEAR(f3, -100 * (0.005 - 0.001), 1e-12);
}

TEST(TangentialLaw, FrictionNeverPutsPowerIntoTheContact) {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-1, 1);
  ContactParams p;
  for (int k = 0; k < 10000; ++k) {
    const double fn = 1 + u(g), vt = u(g) * 0.1, mu = 0.5 + 0.5 * u(g);
    double xi = 0;
    EXPECT_LE(RegularizedFriction::force(p, mu, fn, vt, xi, 1e-5) * vt, 0.0);
    EXPECT_LE(CoulombFriction::force(p, mu, fn, vt, xi, 1e-5) * vt, 0.0);
  }
}

TEST(ContactForce, DecomposesTheRelativeVelocity) {
  ContactParams p;
  double xi = 0;
  // n = x: a relative velocity along y with spins gives v_t = vy + spin term.
  const ContactForce f = contact_force<Law<LinearSpring, PaperDashpot, RegularizedFriction>>(
      p, 10.0, 1, 0, 1e-4, 0.2, 0.05, 0.01, xi, 1e-5);
  EXPECT_DOUBLE_EQ(f.fn, p.k_n * 1e-4 + p.gamma_n * 0.2);
  EXPECT_DOUBLE_EQ(f.ft, -p.of<RegularizedFriction>().gamma_t * (0.05 + 0.01));
}
