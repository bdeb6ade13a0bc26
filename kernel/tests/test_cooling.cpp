// The cooling scene: a granular gas between the rings at rest, its one phase measured, and
// Haff's law for its mean kinetic energy.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "files.hpp"
#include "helpers.hpp"
#include "io/config.hpp"
#include "io/lammps_export.hpp"
#include "run/simulation.hpp"
#include "run_options.hpp"
#include "world/scene_cooling.hpp"

using namespace shearcell;
using namespace shearcell::testing;
using nlohmann::json;

namespace {

// n small disks of Table II (no large ones) between smooth rings of radii 0.1 and R.
json gas(int n, double R, json contact, json cooling) {
  return {{"scene", "cooling"},
          {"species", {{{"count", n}}, {{"count", 0}}}},
          {"walls", {{"inner", {{"radius", 0.1}, {"bump_radius", 0}}}, {"outer", {{"radius", R}, {"bump_radius", 0}}}}},
          {"contact", contact},
          {"cooling", cooling},
          {"output", {{"snapshots", {{"count", 0}}}, {"progress_interval", 1e6}}}};
}

}  // namespace

TEST(Cooling, OnePhaseNamedCoolingIsTheMeasuredOne) {
  const Config c = parse_config(gas(50, 0.2, json::object(), {{"time", 0.5}}));
  const Schedule s = CoolingScene().schedule(c);
  ASSERT_EQ(s.phases.size(), 1u);
  EXPECT_EQ(s.phases[0].name, "cooling");
  EXPECT_EQ(s.phases[0].start, 0.0);
  EXPECT_EQ(s.phases[0].end, 0.5);
  EXPECT_EQ(s.measured, "cooling");
  EXPECT_EQ(c.derived.at("measured_phase"), "cooling");
  EXPECT_EQ(c.derived.at("measured_start"), 0.0);
  EXPECT_FALSE(c.derived.contains("shear_time"));
  // the run file names it and measures from it
  TempDir dir("shearcell_cooling");
  json j = gas(50, 0.2, json::object(), {{"time", 0.2}});
  j["output"]["snapshots"] = {{"interval", 0.1}, {"count", 2}};
  Simulation sim(parse_config(j));
  ASSERT_EQ(sim.run(straight_run(dir / "run.h5")), kOk);
  const H5mdFrame f = read_h5md_frame(dir / "run.h5", 1);
  EXPECT_EQ(f.measured_start, 0.0);
  EXPECT_NEAR(f.time, 0.1, sim.world().dt);
  EXPECT_EQ(f.inner.omega, 0.0);
  EXPECT_EQ(f.outer.omega, 0.0);
}

TEST(Cooling, KeysBelongToTheScene) {
  EXPECT_EQ(error_of({{"cooling", {{"speed", 0.1}}}}).rfind("cooling.speed: only allowed with scene `cooling`", 0), 0u);
  const json base = gas(50, 0.2, json::object(), json::object());
  json omega = base;
  omega["walls"]["inner"]["omega"] = 1.0;
  // refused here, whichever scenes read it
  EXPECT_EQ(error_of(omega).rfind("walls.inner.omega: only allowed with scene `couette`", 0), 0u) << error_of(omega);
  EXPECT_EQ(error_of(omega).find("`cooling`"), std::string::npos) << error_of(omega);
  json shear = base;
  shear["protocol"] = {{"shear_time", 1.0}};
  EXPECT_EQ(error_of(shear).rfind("protocol.shear_time: only allowed with scene `couette` or `particles`", 0), 0u);
  for (const char* key : {"speed", "time"})
    EXPECT_EQ(error_of(gas(50, 0.2, json::object(), {{key, 0.0}})).rfind(std::string("cooling.") + key + ":", 0), 0u) << key;
  EXPECT_EQ(error_of(gas(5000, 0.2, json::object(), json::object())).rfind("species: the disks would cover", 0), 0u);
  // its defaults, from its own declaration, in the resolved config
  const Config c = parse_config(base);
  EXPECT_EQ(c.resolved.at("cooling").at("speed"), CoolingScene::keys[0].def);
  EXPECT_EQ(c.resolved.at("cooling").at("time"), CoolingScene::keys[1].def);
  EXPECT_FALSE(c.resolved.at("fill").contains("phi"));
  EXPECT_FALSE(c.resolved.at("walls").at("inner").contains("omega"));
}

// Every disk inside the annulus and clear of every other; all at the initial speed less the
// centre-of-mass velocity, which is zero.
TEST(Cooling, GasIsPlacedWithoutOverlapAndAtRestAsAWhole) {
  json j = gas(400, 0.2, json::object(), {{"speed", 0.1}});
  j["species"] = {{{"count", 300}}, {{"count", 100}}};
  j["walls"]["outer"]["bump_radius"] = 1e-3;
  Simulation sim(parse_config(j));
  const Disks& d = sim.world().d;
  ASSERT_EQ(d.n, 400u);
  double px = 0, py = 0, p = 0;
  for (std::size_t i = 0; i < d.n; ++i) {
    const double r = std::hypot(d.x[i], d.y[i]);
    EXPECT_GE(r - d.radius[i], 0.1) << i;
    EXPECT_LE(r + d.radius[i], 0.2 - 1e-3) << i;  // clear of the outer bumps
    for (std::size_t k = 0; k < i; ++k) EXPECT_GE(std::hypot(d.x[i] - d.x[k], d.y[i] - d.y[k]), d.radius[i] + d.radius[k]) << i << " " << k;
    px += d.mass[i] * d.vx[i], py += d.mass[i] * d.vy[i], p += d.mass[i] * 0.1;
    EXPECT_NEAR(std::hypot(d.vx[i], d.vy[i]), 0.1, 0.02) << i;
  }
  EXPECT_LT(std::hypot(px, py), 1e-14 * p);
}

// Haff's law: frictionless disks of one size with a constant restitution e cool as
// T(t) = T0 / (1 + t / tau)^2, 1/tau = (1 - e^2) sigma n chi sqrt(pi T0 / m) / 2 in two
// dimensions (T the mean kinetic energy per disk, sigma the diameter, n the number density, chi
// Henderson's contact value (1 - 7 phi / 16) / (1 - phi)^2). From the energy a collision loses
// on average, (1 - e^2) T, and the collision rate per disk, 2 sigma n chi sqrt(pi T / m).
// Measured over two Haff times, where the gas stays homogeneous, in two seeds; the walls' share
// of the collisions (a few per cent at this density) and the gas's own fluctuations are the
// tolerance (seeds 1 and 2 deviate by at most 2.1 % and 4.1 %).
TEST(Cooling, MeanKineticEnergyFollowsHaffsLaw) {
  const double R = 0.5, speed = 0.1;
  const int n = 2900;
  for (int seed : {1, 2}) {
    json j = gas(n, R, {{"e_n", 0.9}, {"tangential_law", "none"}}, {{"speed", speed}, {"time", 6.0}});
    j["numerics"] = {{"preset", "fast"}};
    j["seed"] = seed;
    const Config c = parse_config(j);
    // the restitution of a head-on collision as the kernel integrates it (contact.e_n sets the
    // formula's, which differs from it in the third digit)
    const double e = c.derived.at("pairs").at("small-small").at("e_n_exact").get<double>();
    Simulation sim(c);
    sim.init();
    const double sigma = 7.42e-3, area = M_PI * (R * R - 0.1 * 0.1), density = n / area;
    const double phi = density * M_PI * sigma * sigma / 4, chi = (1 - 7 * phi / 16) / ((1 - phi) * (1 - phi));
    auto temperature = [&](const ObservableRow& o) { return o[0] / n; };
    const double t0 = temperature(sim.observe());
    const double tau = 2 / ((1 - e * e) * sigma * density * chi * std::sqrt(M_PI * t0 / kSmallMass));
    ASSERT_LT(2 * tau, 6.0);
    double worst = 0;
    for (double frac : {0.25, 0.5, 1.0, 1.5, 2.0}) {
      while (sim.world().t < frac * tau) sim.advance(std::max(1L, std::lround((frac * tau - sim.world().t) / sim.world().dt)));
      const double haff = 1 / ((1 + sim.world().t / tau) * (1 + sim.world().t / tau));
      const double measured = temperature(sim.observe()) / t0;
      worst = std::max(worst, std::abs(measured / haff - 1));
      EXPECT_NEAR(measured / haff, 1.0, 0.07) << "seed " << seed << ", t = " << sim.world().t << " s, tau = " << tau
                                              << " s: T/T0 = " << measured << ", Haff " << haff;
    }
    std::cout << "Haff, seed " << seed << ": tau = " << tau << " s, worst relative deviation over 2 tau " << worst << "\n";
  }
}
