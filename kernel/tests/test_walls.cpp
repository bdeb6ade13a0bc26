// Walls and bottom friction: a rough rotating ring drags a disk along; Eq. 7 stops a disk
// in v0 / (mu_bottom g).
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "io/config.hpp"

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

// A disk squeezed between the smooth outer ring and two bumps of the rough inner ring, in
// the valley between the bumps: with both rings at rest it settles and stays there, touching
// all three (the rings push, and do not drag). The same disk on a turning ring is dragged
// along (RotatingRoughRingDragsADisk).
TEST(Walls, StaticRingHoldsADiskAtRest) {
  const double rin = 0.1032, b = 1e-3, spacing = 5e-3, a = kSmallRadius, overlap = 2e-5;
  const int bumps = static_cast<int>(std::floor(2 * M_PI * rin / spacing));  // as make_ring counts them
  const double valley = M_PI / bumps;  // between the bumps at angles 0 and 2 pi / bumps
  // Centre on the valley's bisector, overlapping each bump by `overlap`.
  const double half_chord = rin * std::sin(valley), reach = a + b - overlap;
  const double rd = rin * std::cos(valley) + std::sqrt(reach * reach - half_chord * half_chord);
  nlohmann::json cfg = particles_config({{rd * std::cos(valley), rd * std::sin(valley)}}, nlohmann::json::object(), 20);
  cfg["walls"] = {{"enabled", true},
                  {"inner", {{"radius", rin}, {"omega", 0.0}, {"bump_radius", b}, {"bump_spacing", spacing}}},
                  {"outer", {{"radius", rd + a - overlap}, {"omega", 0.0}, {"bump_radius", 0.0}}}};
  cfg["bottom_friction"] = {{"mu", 2e-5}};
  Simulation sim(parse_config(cfg));
  World& w = sim.world();
  sim.init();
  ASSERT_EQ(w.b.n_inner, static_cast<std::size_t>(bumps));
  sim.advance(static_cast<long>(10.0 / w.dt));  // the radial rattle dies out
  const double x = w.d.x[0], y = w.d.y[0];
  sim.advance(static_cast<long>(5.0 / w.dt));
  const ObservableRow r = sim.observe();
  EXPECT_EQ(r[5], 3.0) << "the disk should touch two bumps and the outer ring";  // n_contacts
  EXPECT_NEAR(std::atan2(w.d.y[0], w.d.x[0]), valley, 1e-9) << "the disk left the valley";
  EXPECT_LT(std::hypot(w.d.x[0] - x, w.d.y[0] - y), 1e-9) << "the disk still moves";
  EXPECT_LT(std::hypot(w.d.vx[0], w.d.vy[0]), 1e-9);
  EXPECT_LT(std::abs(w.d.w[0]), 1e-6);
  EXPECT_GT(r[2], 0.0) << "the contacts should be loaded (elastic energy)";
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
