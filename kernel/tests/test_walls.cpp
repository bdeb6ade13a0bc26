// Walls and bottom friction: a rough rotating ring drags a disk along; Eq. 7 stops a disk
// in v0 / (mu_bottom g).
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace shearcell;
using namespace shearcell::testing;

TEST(Walls, RotatingRoughRingDragsADisk) {
  // One disk squeezed between the rough inner ring (turning) and a smooth outer ring.
  const double rin = 0.1032, a = kSmallRadius, bump = 1e-3;
  const double rdisk = rin + bump + a - 2e-5;  // just touching the inner bumps' crest
  nlohmann::json cfg = particles_config({{rdisk, 0}}, {{"mu_wall", 0.0}}, 20);
  cfg["walls"] = {{"enabled", true},
                  {"inner", {{"radius", rin}, {"omega", 0.1}}},
                  {"outer", {{"radius", rdisk + a - 2e-5}, {"omega", 0}, {"bump_radius", 0}}}};
  Simulation sim(parse_config(cfg));
  World& w = sim.world();
  sim.init();
  sim.advance(static_cast<long>(10.0 / w.dt));
  const double angle = std::atan2(w.d.y[0], w.d.x[0]);
  // The ring turned 1 rad; a disk rolling on it without slip advances by about half of that.
  EXPECT_GT(angle, 0.2) << "the disk moved by " << angle << " rad while the ring turned 1 rad";
  EXPECT_LT(angle, 1.0);
}

TEST(Walls, StaticRingHoldsADiskAtRest) {
  nlohmann::json cfg = particles_config({{0.15, 0}}, nlohmann::json::object(), 5);
  cfg["walls"] = {{"enabled", true}, {"inner", {{"omega", 0.0}}}};
  cfg["bottom_friction"] = {{"mu", 2e-5}};
  Simulation sim(parse_config(cfg));
  sim.init();
  sim.advance(10000);
  EXPECT_EQ(sim.world().d.vx[0], 0.0);
  EXPECT_EQ(sim.world().d.x[0], 0.15);
}

TEST(BottomFriction, StopsA1cmPerSecondDiskIn51Seconds) {
  nlohmann::json cfg = particles_config({{0, 0, 0.01}}, nlohmann::json::object(), 60);
  cfg["bottom_friction"] = {{"mu", 2e-5}};
  Simulation sim(parse_config(cfg));
  World& w = sim.world();
  sim.init();
  double t_stop = -1;
  for (long k = 0; k < static_cast<long>(60 / w.dt) && t_stop < 0; k += 100) {
    sim.advance(100);
    if (std::hypot(w.d.vx[0], w.d.vy[0]) < 1e-6) t_stop = w.t;  // 1e-4 of the start speed
  }
  const double analytic = 0.01 / (2e-5 * 9.81);  // 50.97 s
  EXPECT_NEAR(t_stop, analytic, 0.01 * analytic) << "stopped at " << t_stop << " s";
  EXPECT_NEAR(t_stop, 51.0, 0.51);
  // And it stays stopped, never reversing.
  sim.advance(10000);
  EXPECT_GE(w.d.vx[0], 0.0);
  EXPECT_LT(std::abs(w.d.vx[0]), 1e-6);
}
