// The oscillating scene: couette's preparation, then rings whose angle is the sinusoidal
// strain omega T / (2 pi) sin(2 pi tau / T), and a first layer of disks that follows the ring's
// direction through every reversal.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"
#include "io/config.hpp"
#include "run/simulation.hpp"
#include "world/scene_couette.hpp"
#include "world/scene_oscillating.hpp"

using namespace shearcell;
using namespace shearcell::testing;
using nlohmann::json;

namespace {

// spring_cell's disks between rings of radii 0.05 and 0.09 m, as many as the paper's phi = 0.811
// puts there (about 320), compressed; the inner ring oscillating at an amplitude of 0.5 s-1, no
// output.
json cell(json oscillating) {
  json j = spring_cell();
  j["scene"] = "oscillating";
  j["fill"] = {{"phi", 0.811}};
  j["protocol"].erase("shear_time");
  j["oscillating"] = std::move(oscillating);
  j["output"] = {{"snapshots", {{"count", 0}}}, {"progress_interval", 1e6}};
  return j;
}

// Steps until the simulated time reaches t.
long steps_to(const World& w, double t) { return std::max(0L, static_cast<long>(std::ceil((t - w.t) / w.dt))); }

// The disks' mean angular velocity about the axis, of those within 1.5 small diameters of the
// inner ring's surface (the first layer).
double first_layer_rotation(const World& w) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < w.d.n; ++i) {
    const double r2 = w.d.x[i] * w.d.x[i] + w.d.y[i] * w.d.y[i];
    if (std::sqrt(r2) - w.inner.radius > 1.5 * 2 * kSmallRadius) continue;
    sum += (w.d.x[i] * w.d.vy[i] - w.d.y[i] * w.d.vx[i]) / r2;
    ++n;
  }
  return n ? sum / n : NAN;
}

}  // namespace

TEST(Oscillating, PreparedAsCouetteAndShearedForItsCycles) {
  const Config c = parse_config(cell({{"period", 0.4}, {"cycles", 2.5}}));
  const Schedule s = OscillatingScene().schedule(c);
  json steady = spring_cell();
  steady["fill"] = {{"phi", 0.811}};
  const Schedule couette = CouetteScene().schedule(parse_config(steady));
  ASSERT_EQ(s.phases.size(), 3u);
  for (std::size_t k = 0; k < 2; ++k) {  // the same preparation
    EXPECT_EQ(s.phases[k].name, couette.phases[k].name);
    EXPECT_EQ(s.phases[k].start, couette.phases[k].start);
    EXPECT_EQ(s.phases[k].end, couette.phases[k].end);
  }
  EXPECT_EQ(s.phases[2].name, kShear);
  EXPECT_EQ(s.measured, kShear);
  EXPECT_NEAR(s.phases[2].end - s.phases[2].start, 1.0, 1e-12);
  EXPECT_EQ(s.end, s.phases[2].end);
}

TEST(Oscillating, KeysAreItsOwnOrCouettesPreparation) {
  const json base = cell(json::object());
  EXPECT_EQ(error_of(base), "");  // fill.*, protocol.compression_rate, relax_time, walls.*.omega are shared
  json couette = spring_cell();
  couette["oscillating"] = {{"period", 1.0}};
  EXPECT_EQ(error_of(couette).rfind("oscillating.period: only allowed with scene `oscillating`", 0), 0u) << error_of(couette);
  json shear = base;
  shear["protocol"]["shear_time"] = 1.0;
  EXPECT_EQ(error_of(shear).rfind("protocol.shear_time: only allowed with scene `couette` or `particles`", 0), 0u)
      << error_of(shear);
  json turning = base;
  turning["protocol"]["rotate_in_preparation"] = true;
  EXPECT_EQ(error_of(turning).rfind("protocol.rotate_in_preparation: only allowed with scene `couette`", 0), 0u)
      << error_of(turning);
  json still = base;
  still["walls"]["inner"]["omega"] = 0.0;
  EXPECT_EQ(error_of(still).rfind("walls.inner.omega: both rings' amplitudes are 0", 0), 0u) << error_of(still);
  for (const char* key : {"period", "cycles"})
    EXPECT_EQ(error_of(cell({{key, 0.0}})).rfind(std::string("oscillating.") + key + ":", 0), 0u) << key;
  const Config c = parse_config(base);
  EXPECT_EQ(c.resolved.at("oscillating").at("period"), OscillatingScene::keys[0].def);
  EXPECT_EQ(c.resolved.at("oscillating").at("cycles"), OscillatingScene::keys[1].def);
  EXPECT_FALSE(c.resolved.at("protocol").contains("shear_time"));
}

// Each ring's angle is the integral of its angular velocity, omega cos(2 pi tau / T), at every
// step of the shear, and its bumps are turned by that angle; before the shear both rest.
TEST(Oscillating, RingsFollowTheSinusoidalStrain) {
  json j = cell({{"period", 0.2}, {"cycles", 2}});
  j["walls"]["outer"]["omega"] = -0.3;  // both oscillate, in opposite senses
  Simulation sim(parse_config(j));
  World& w = sim.world();
  const double start = w.cfg.derived.at("measured_start"), T = 0.2;
  sim.advance(steps_to(w, start) - 2);
  EXPECT_EQ(w.inner.omega, 0.0);
  EXPECT_EQ(w.inner.angle, 0.0);
  const double bump0 = std::atan2(w.b.y[0], w.b.x[0]);
  double largest = 0;
  while (w.t < start + 2 * T) {
    const double tau = w.t - start;  // a step sets the rings at its start, then moves the disks
    sim.advance(1);
    if (tau < 0) continue;
    EXPECT_NEAR(w.inner.omega, 0.5 * std::cos(2 * M_PI * tau / T), 1e-12) << tau;
    EXPECT_NEAR(w.outer.omega, -0.3 * std::cos(2 * M_PI * tau / T), 1e-12) << tau;
    EXPECT_NEAR(w.inner.angle, 0.5 * T / (2 * M_PI) * std::sin(2 * M_PI * tau / T), 1e-12) << tau;
    EXPECT_NEAR(w.outer.angle, -0.3 * T / (2 * M_PI) * std::sin(2 * M_PI * tau / T), 1e-12) << tau;
    EXPECT_NEAR(std::remainder(std::atan2(w.b.y[0], w.b.x[0]) - bump0 - w.inner.angle, 2 * M_PI), 0.0, 1e-9) << tau;
    largest = std::max(largest, std::abs(w.inner.angle));
  }
  EXPECT_NEAR(largest, 0.5 * T / (2 * M_PI), 1e-6);  // the strain amplitude, reached at every quarter period
}

// Sheared back and forth, the disks next to the turning ring follow its direction: in each of
// two cycles they turn with the ring while it turns forward (tau within T/10 of a whole period)
// and against it while it turns back (within T/10 of a half period).
TEST(Oscillating, FirstLayerFollowsTheRingThroughEveryReversal) {
  const double T = 1.0, amplitude = 0.5;
  Simulation sim(parse_config(cell({{"period", T}, {"cycles", 2}})));
  World& w = sim.world();
  const double start = w.cfg.derived.at("measured_start");
  sim.advance(steps_to(w, start));
  for (int half = 0; half < 4; ++half) {
    double sum = 0;
    int n = 0;
    for (double tau = half * T / 2 + (half ? -0.1 : 0.0) * T; tau <= half * T / 2 + 0.1 * T; tau += 0.01 * T) {
      sim.advance(steps_to(w, start + tau));
      sum += first_layer_rotation(w);
      ++n;
    }
    const double mean = sum / n, forward = half % 2 == 0 ? 1.0 : -1.0;
    std::printf("half period %d: first layer turns at %.3f of the ring's amplitude\n", half, mean / amplitude);
    EXPECT_GT(forward * mean, 0.2 * amplitude) << half;  // measured 0.37-0.45
  }
}
