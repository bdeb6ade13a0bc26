// The couette preparation's options (the candidates of docs/jammed.md, "What jammed the paper's
// 2911 disks"): a stepped compression, the rings turning while the packing forms, and a
// tangential law of its own before the shear; each leaves the default run as it was.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"
#include "io/config.hpp"
#include "world/scene_couette.hpp"

using namespace shearcell;
using namespace shearcell::testing;

namespace {

// About 330 disks in a small cell, jammed by its compression, a short shear; `protocol` adds to the default protocol.
nlohmann::json cell(nlohmann::json protocol) {
  nlohmann::json p = {{"compression_rate", 0.05}, {"relax_time", 0.2}, {"shear_time", 0.3}};
  if (!protocol.is_null()) p.update(protocol);
  return {{"species", {{{"count", 180}}, {{"count", 20}}}},
          {"walls", {{"inner", {{"radius", 0.05}, {"omega", 1.0}}}, {"outer", {{"radius", 0.09}}}}},
          {"contact", {{"alpha", 0.5}}},
          {"fill", {{"phi", 0.83}}},
          {"protocol", p},
          {"output", {{"snapshots", {{"count", 0}}}, {"progress_interval", 1e6}}}};
}

double compression_end(const Simulation& sim) { return sim.schedule().phase(CouetteScene::kCompression).end; }

}  // namespace

TEST(Preparation, SteppedCompressionRestsBetweenEqualStrokes) {
  const double rate = 0.05, pause = 0.25;
  Simulation plain(parse_config(cell({})));
  Simulation sim(parse_config(cell({{"compression_steps", 3}, {"compression_pause", pause}})));
  const Schedule& s = sim.schedule();
  World& w = sim.world();
  const double fill = CouetteScene().fill_radius(w.cfg), end = compression_end(sim);
  const double travel = fill - 0.09, stroke = travel / (3 * rate);
  EXPECT_DOUBLE_EQ(compression_end(plain), travel / rate);
  EXPECT_NEAR(end, travel / rate + 2 * pause, 1e-12);
  EXPECT_NEAR(s.start_of(kShear), end + 0.2, 1e-12);
  auto at = [&](double t) {
    set_rings(w, s, t);
    return std::pair{w.outer.radius, w.outer.radial_speed};
  };
  // half way through the first stroke, in the first rest, in the second stroke, in the second rest
  EXPECT_NEAR(at(0.5 * stroke).first, fill - rate * 0.5 * stroke, 1e-12);
  EXPECT_DOUBLE_EQ(at(0.5 * stroke).second, -rate);
  EXPECT_NEAR(at(stroke + 0.5 * pause).first, fill - travel / 3, 1e-12);
  EXPECT_DOUBLE_EQ(at(stroke + 0.5 * pause).second, 0.0);
  EXPECT_NEAR(at(1.5 * stroke + pause).first, fill - travel / 2, 1e-12);
  EXPECT_NEAR(at(2 * stroke + 1.5 * pause).first, fill - 2 * travel / 3, 1e-12);
  EXPECT_DOUBLE_EQ(at(2 * stroke + 1.5 * pause).second, 0.0);
  EXPECT_NEAR(at(end - 1e-9).first, 0.09, 1e-9);
  EXPECT_DOUBLE_EQ(at(end).first, 0.09);
}

TEST(Preparation, RotatingRingsTurnFromTheStartWithTheirShearAngle) {
  Simulation sim(parse_config(cell({{"rotate_in_preparation", true}})));
  const Schedule& s = sim.schedule();
  World& w = sim.world();
  const double shear_start = s.start_of(kShear);
  for (double t : {0.0, 0.5 * compression_end(sim), compression_end(sim) + 0.1, shear_start + 0.1}) {
    set_rings(w, s, t);
    EXPECT_DOUBLE_EQ(w.inner.omega, 1.0) << "t = " << t;
    EXPECT_NEAR(w.inner.angle, 1.0 * (t - shear_start), 1e-12) << "t = " << t;
  }
  // the default: at rest until the shear starts, then the same angle
  Simulation plain(parse_config(cell({})));
  World& p = plain.world();
  set_rings(p, plain.schedule(), 0.5 * compression_end(plain));
  EXPECT_EQ(p.inner.omega, 0.0);
  set_rings(p, plain.schedule(), plain.schedule().start_of(kShear) + 0.1);
  EXPECT_NEAR(p.inner.angle, 0.1, 1e-12);
}

// Eq. 3 before the shear: every sliding contact carries the full mu f_n; Eq. 4 after it: the
// slow contacts carry less (gamma_t |v_t| < mu f_n).
TEST(Preparation, PreparationLawActsUntilTheShearStarts) {
  Simulation sim(parse_config(cell({{"preparation_tangential_law", "coulomb"}})));
  const Config& c = sim.world().cfg;
  const World& w = sim.world();
  sim.init();
  auto share_at_cap = [&] {
    const Recorder& r = sim.last_record();
    int at_cap = 0, sliding = 0;
    for (const ContactRow& row : r.rows) {
      if (row.kind != kDisk || row.fn <= 0 || row.ft == 0) continue;
      ++sliding;
      if (std::abs(std::abs(row.ft) - c.mu_disk * row.fn) <= 1e-5f * row.fn) ++at_cap;
    }
    EXPECT_GT(sliding, 20);
    return static_cast<double>(at_cap) / std::max(sliding, 1);
  };
  const long shear = std::lround(sim.schedule().start_of(kShear) / w.dt);
  sim.advance(shear - 100);
  sim.observe();
  EXPECT_EQ(share_at_cap(), 1.0) << "before the shear: Eq. 3";
  sim.advance(shear - w.step + 2000);
  sim.observe();
  EXPECT_LT(share_at_cap(), 0.5) << "after the shear starts: Eq. 4";
}

TEST(Preparation, OneStrokeIgnoresThePause) {
  // a pause comes after each stroke but the last: one stroke is the plain compression, step for step
  Simulation a(parse_config(cell({}))), b(parse_config(cell({{"compression_pause", 0.5}})));
  EXPECT_EQ(compression_end(a), compression_end(b));
  a.init();
  b.init();
  const long n = std::lround(a.schedule().start_of(kShear) / a.world().dt) + 500;
  a.advance(n);
  b.advance(n);
  for (std::size_t i = 0; i < a.world().d.n; ++i) {
    ASSERT_EQ(a.world().d.x[i], b.world().d.x[i]);
    ASSERT_EQ(a.world().d.vy[i], b.world().d.vy[i]);
  }
}

TEST(Preparation, SpringPreparationNeedsAlpha) {
  nlohmann::json cfg = cell({{"preparation_tangential_law", "spring"}});
  cfg["contact"]["alpha"] = 0.0;
  try {
    parse_config(cfg);
    FAIL() << "accepted a spring preparation with alpha = 0";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("protocol.preparation_tangential_law"), std::string::npos) << e.what();
  }
}
