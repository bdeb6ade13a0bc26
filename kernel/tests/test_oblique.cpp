// Oblique collision: a Cundall-Strack spring (Eq. 5) stores the tangential slip and gives it
// back, so the tangential velocity at the contact reverses; the viscous law (Eq. 4) only
// brakes it. With disks (I = m a^2/2) the tangential oscillation runs sqrt(3 alpha) times
// faster than the normal one, so alpha = 0.5 reverses within one contact.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "io/config.hpp"

using namespace shearcell;
using namespace shearcell::testing;

namespace {

// Returns v_t at first touch and after separation.
std::pair<double, double> oblique(const nlohmann::json& contact) {
  const double v = 0.01, gap = 1e-4;
  nlohmann::json cfg = particles_config({{-kSmallRadius - gap, 0, v, 0.004}, {kSmallRadius + gap, 0, -v, -0.004}}, contact, 0.1);
  Simulation sim(parse_config(cfg));
  World& w = sim.world();
  sim.init();
  double before = 0, after = 0;
  bool touched = false;
  for (long k = 0; k < 100000; ++k) {
    const double d = std::hypot(w.d.x[1] - w.d.x[0], w.d.y[1] - w.d.y[0]);
    const bool in = d < 2 * kSmallRadius;
    if (in && !touched) {
      touched = true;
      before = tangential_velocity(w, v, 0.004, 0, -v, -0.004, 0);
    }
    if (touched && !in) {
      after = tangential_velocity(w, w.d.vx[0], w.d.vy[0], w.d.w[0], w.d.vx[1], w.d.vy[1], w.d.w[1]);
      break;
    }
    sim.advance(1);
  }
  EXPECT_TRUE(touched);
  return {before, after};
}

}  // namespace

TEST(Oblique, SpringReversesTheTangentialVelocity) {
  const auto [before, after] = oblique({{"tangential_law", "spring"}, {"alpha", 0.5}, {"mu_disk", 10.0}});
  ASSERT_GT(std::abs(before), 1e-3);
  EXPECT_LT(after * before, 0) << "v_t before " << before << ", after " << after;
}

TEST(Oblique, ViscousLawDoesNotReverseIt) {
  const auto [before, after] = oblique({{"tangential_law", "regularized"}, {"mu_disk", 10.0}});
  ASSERT_GT(std::abs(before), 1e-3);
  EXPECT_GE(after * before, 0) << "v_t before " << before << ", after " << after;
  EXPECT_LT(std::abs(after), std::abs(before));
}
