// The numerics at their extremes (docs/accuracy.md, "The extremes"): for each, the
// run either stays stable and gives a physically sane result, asserted here as the physics
// expected (energy never grows with dissipation on, e_n against the exact law, a stopped
// disk's stopping time, |f_t| <= mu f_n, no disk outside the cell), or it stops with a clear
// message: exit 2 before any step, or exit 3 with no result file. Small cells, seconds each.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "collision_scan.hpp"
#include "helpers.hpp"
#include "io/config.hpp"
#include "world/scene_couette.hpp"

using namespace shearcell;
using namespace shearcell::testing;

namespace {

// A small Couette cell: R_in = 4 cm, R_out = 8 cm (about 260 disks at the paper's phi),
// omega = 1 s^-1 (0.04 m/s at the wall), fast compression, short relaxation.
nlohmann::json small_cell(const nlohmann::json& patch, double shear_time = 1.0) {
  nlohmann::json cfg = {
      {"walls", {{"inner", {{"radius", 0.04}, {"omega", 1.0}}}, {"outer", {{"radius", 0.08}}}}},
      {"fill", {{"phi", 0.811}}},
      {"protocol", {{"compression_rate", 0.05}, {"relax_time", 0.2}, {"shear_time", shear_time}}},
      {"output", {{"snapshots", {{"count", 0}}}, {"progress_interval", 1e6}}}};
  cfg.merge_patch(patch);
  return cfg;
}

// Runs a whole schedule; every `every` steps one recorded step is passed to `look` (forces and
// contacts of that instant in sim.last_record()).
void run_all(Simulation& sim, long every, const std::function<void(const ObservableRow&)>& look) {
  sim.init();
  const long n = sim.total_steps();
  while (sim.world().step < n) {
    sim.advance(std::min(every - 1, n - sim.world().step));
    if (sim.world().step >= n) break;
    look(sim.observe());
  }
}

double total_energy(const ObservableRow& o) { return o[0] + o[1] + o[2]; }

// The energy balance of the shear phase: the rings' work on the disks, W = -int(tau omega) dt
// summed over both rings (tau: the torque the disks exert on a ring), against the change of
// the disks' energy E (kinetic, rotational, elastic). Contacts and bottom friction only
// dissipate, so D(t) = W(t) - (E(t) - E(shear start)) never falls below zero, up to the
// O((dt/t_c)^2) energy error inside contacts (measured at most 4e-5 of E + W here).
struct Balance {
  double worst = 0, work = 0, e0 = 0, max_overlap = 0;
};

Balance shear_with_balance(Simulation& sim, const std::function<void(const ObservableRow&)>& look = {}) {
  sim.init();
  const World& w = sim.world();
  sim.advance(std::lround(sim.schedule().start_of(kShear) / w.dt) - w.step);
  Balance b;
  b.e0 = -1;
  const long n = sim.total_steps();
  while (w.step < n) {
    const ObservableRow o = sim.observe();
    if (b.e0 < 0) b.e0 = total_energy(o);
    b.worst = std::min(b.worst, b.work - (total_energy(o) - b.e0));
    b.max_overlap = std::max(b.max_overlap, o[6]);
    b.work += -(o[3] * w.inner.omega + o[4] * w.outer.omega) * w.dt;
    if (look) look(o);
  }
  return b;
}

void expect_no_energy_gain(const Balance& b, const std::string& what) {
  EXPECT_GT(b.work, 0) << what << ": the ring did no work";
  EXPECT_GE(b.worst, -1e-4 * (b.e0 + b.work)) << what << ": the disks gained " << -b.worst << " J more than the rings gave";
}

// Every disk between the rings (the bumps reach 1 mm into the gap): nothing tunnelled out.
void expect_inside(const World& w) {
  for (std::size_t i = 0; i < w.d.n; ++i) {
    const double r = std::hypot(w.d.x[i], w.d.y[i]);
    ASSERT_GT(r, w.cfg.inner.radius) << "disk " << i << " inside the inner ring at t = " << w.t;
    ASSERT_LT(r, w.outer.radius) << "disk " << i << " outside the outer ring at t = " << w.t;
  }
}

struct Cli {
  int status;
  std::string err;
  bool any_file;  // OUT.h5 or OUT.h5.partial or a checkpoint left behind
};

Cli run_cli(const nlohmann::json& cfg, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto in = dir / ("shearcell_extreme_" + name + ".json"), err = dir / ("shearcell_extreme_" + name + ".err");
  const auto out = dir / ("shearcell_extreme_" + name + ".h5");
  std::ofstream(in) << cfg.dump();
  for (const char* s : {"", ".partial", ".ckpt", ".ckpt.data"}) std::filesystem::remove(out.string() + s);
  const int status = std::system((std::string(SHEARCELL_BIN) + " run " + in.string() + " -o " + out.string() +
                                  " --quiet 2> " + err.string()).c_str());
  std::ifstream e(err);
  Cli r{WEXITSTATUS(status), std::string((std::istreambuf_iterator<char>(e)), {}), false};
  for (const char* s : {"", ".partial", ".ckpt", ".ckpt.data"}) r.any_file |= std::filesystem::exists(out.string() + s);
  return r;
}

}  // namespace

// ---- e_n = 0.01 and 0.99 ----------------------------------------------------------------

// Nearly elastic: every integrator within 0.1% of the exact e_n at the paper's step, over all
// contact phases (measured <= 0.03%).
TEST(Extremes, RestitutionNearlyElastic099) {
  for (const char* integ : {"verlet", "gear", "euler"}) {
    const ScanResult r = scan(60, integ, {{"e_n", 0.99}});
    EXPECT_NEAR(r.exact.e_n, 0.99, 0.001);
    EXPECT_LT(r.e_max, 0.001) << integ;
    EXPECT_LT(r.t_max, 0.002) << integ;
  }
}

// Nearly plastic: gamma_n from e_n = 0.01 by the paper's formula is 0.83 of critical damping,
// and the paper's law (dashpot dropped where it would attract) rebounds with e_n = 0.334,
// not 0.01: the collision is measured against that exact value. The formula's t_c (4.0 ms)
// is 1.8 times the true contact (2.3 ms), so t_c/dt = 60 resolves the contact with 34
// steps: errors are larger than at Table II (measured, largest over phases: Verlet 6.3%,
// Gear 8.0%, Euler 11.9%; 2.6-4.2% at t_c/dt = 200).
TEST(Extremes, RestitutionNearlyPlastic001) {
  const struct { const char* integ; double tol60, tol200; } cases[] = {
      {"verlet", 0.08, 0.03}, {"gear", 0.10, 0.03}, {"euler", 0.15, 0.05}};
  for (const auto& c : cases) {
    const ScanResult r = scan(60, c.integ, {{"e_n", 0.01}});
    EXPECT_NEAR(r.exact.e_n, 0.334, 0.001) << "the exact rebound of the paper's law";
    EXPECT_LT(r.e_max, c.tol60) << c.integ;
    EXPECT_LT(scan(200, c.integ, {{"e_n", 0.01}}).e_max, c.tol200) << c.integ;
  }
}

// With the rings at rest after compression, a cell only loses energy, whatever e_n: the total
// (kinetic, rotational, elastic) may rise inside a contact by O((dt/t_c)^2) of the contact
// energy, beyond 1e-3 of the running minimum it must not, and the motion dies out.
TEST(Extremes, DissipationNeverAddsEnergyAtEitherRestitution) {
  for (double e_n : {0.01, 0.99}) {
    nlohmann::json cfg = small_cell({{"contact", {{"gamma_n", nullptr}, {"e_n", e_n}}},
                                     {"walls", {{"inner", {{"omega", 0.0}}}}}});
    Simulation sim(parse_config(cfg));
    const double t_rest = sim.schedule().phase(CouetteScene::kCompression).end;
    double lowest = INFINITY, first = -1, last = 0;
    run_all(sim, 50, [&](const ObservableRow& o) {
      if (sim.world().t <= t_rest) return;
      const double e = total_energy(o);
      if (first < 0) first = o[0] + o[1];
      EXPECT_LE(e, lowest + 1e-3 * lowest) << "e_n = " << e_n << ": energy rose at t = " << sim.world().t;
      lowest = std::min(lowest, e);
      last = o[0] + o[1];
    });
    // The elastic energy the rings hold in the packing stays; the motion dies out.
    EXPECT_LT(last, 1e-3 * first) << "e_n = " << e_n << ": kinetic energy at the end vs at the end of compression";
    expect_inside(sim.world());
  }
}

// ---- gamma_n above critical damping -------------------------------------------------------

// The paper's t_c = pi / omega has no real omega above critical damping, and dt derives from
// it: the kernel refuses before any step (exit 2), naming the key.
TEST(Extremes, OverdampedContactIsRefusedBeforeAnyStep) {
  const double critical = 2 * std::sqrt(352.1 * kSmallMass / 2);  // 2 sqrt(k_n m_eff)
  const Cli r = run_cli(small_cell({{"contact", {{"gamma_n", 3 * critical}}}}), "overdamped");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("contact.gamma_n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("critical damping"), std::string::npos) << r.err;
  EXPECT_FALSE(r.any_file);
}

// ---- t_c/dt lowered until it fails ---------------------------------------------------------

// The stability limit of each integrator, measured in this cell (compression at 0.05 m/s):
// Verlet unstable at t_c/dt <= 5, Euler <= 3, Gear <= 15 (in the reference cell and the smoke
// cell: <= 4 / <= 5, <= 3, <= 12; docs/accuracy.md). Well below it the run goes unstable and
// the stepper stops it (UnstableError, exit 3 on the command line); at the config floor, 10
// (Verlet, Euler) and 20 (Gear), the same cell runs through. The floor is bypassed (c.dt set
// after validation) to reach the unstable side.
TEST(Extremes, EachIntegratorFailsBelowItsStabilityLimitAndTheFailureIsDetected) {
  const struct { const char* integ; double unstable, stable; } cases[] = {
      {"verlet", 3, 10}, {"euler", 2, 10}, {"gear", 8, 20}};
  for (const auto& c : cases) {
    for (double r : {c.unstable, c.stable}) {
      Config cfg = parse_config(small_cell({{"numerics", {{"integrator", c.integ}}}}, 0.5));
      cfg.dt *= cfg.tc_over_dt / r;
      cfg.tc_over_dt = r;
      Simulation sim(cfg);
      bool threw = false;
      try {
        run_all(sim, 200, [](const ObservableRow&) {});
      } catch (const UnstableError& e) {
        threw = true;
        EXPECT_NE(std::string(e.what()).find("unstable at t ="), std::string::npos) << e.what();
      }
      EXPECT_EQ(threw, r == c.unstable) << c.integ << " at t_c/dt = " << r;
      if (!threw) expect_inside(sim.world());
    }
  }
}

// The config floor: t_c/dt below 10 (Verlet, Euler) or 20 (Gear) is refused before any step,
// naming the key and the integrator. At the floor a head-on collision's e_n stays within 15%
// of the exact law at every contact phase (measured: Verlet 13.5%, Euler 11.5%, Gear 3.3%);
// just below it Verlet and Euler reach 27% and 24% (t_c/dt = 8), and Gear is unstable in the
// cell of the test above at 15.
TEST(Extremes, TimeStepFloorPerIntegrator) {
  const struct { const char* integ; double floor; } cases[] = {{"verlet", 10}, {"euler", 10}, {"gear", 20}};
  for (const auto& c : cases) {
    try {
      parse_config(small_cell({{"numerics", {{"integrator", c.integ}, {"tc_over_dt", c.floor - 0.1}}}}));
      ADD_FAILURE() << c.integ << ": t_c/dt below the floor was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("numerics.tc_over_dt"), std::string::npos) << e.what();
    }
    EXPECT_LT(scan(c.floor, c.integ).e_max, 0.15) << c.integ;
  }
  const Cli r = run_cli(small_cell({{"numerics", {{"integrator", "gear"}, {"tc_over_dt", 15}}}}), "gear15");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("gear"), std::string::npos) << r.err;
  EXPECT_FALSE(r.any_file);
}

// A run that goes unstable leaves no file that could pass for a result: exit 3, a message
// with the time and the disks, no OUT.h5, no .partial, no checkpoint. Two disks fired at each
// other at 5 m/s overlap far beyond max_overlap_fraction within the first contact.
TEST(Extremes, AnUnstableRunIsReportedAndNotWritten) {
  nlohmann::json cfg = particles_config({{-kSmallRadius - 1e-3, 0, 5.0}, {kSmallRadius + 1e-3, 0, -5.0}},
                                        {{"tangential_law", "none"}}, 0.01);
  cfg["output"]["checkpoint_interval"] = 1e-4;  // a checkpoint exists before the failure
  const Cli r = run_cli(cfg, "unstable");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("unstable at t ="), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("disks 0 and 1"), std::string::npos) << r.err;
  EXPECT_FALSE(r.any_file);
}

// ---- phi = 0.834 and denser ---------------------------------------------------------------

// The paper's blocked packing, and one far denser (geometric phi 0.87, beyond random close
// packing, overlaps up to a third of a radius during compression): both run, no disk is
// squeezed through a ring or the bumps, and in the shear the disks never gain more energy
// than the ring gives them.
TEST(Extremes, DensePackingsStayInsideTheCellAndDissipate) {
  for (double phi : {0.834, 0.88}) {
    Simulation sim(parse_config(small_cell({{"fill", {{"phi", phi}}}}, 0.5)));
    const Balance b = shear_with_balance(sim);
    expect_inside(sim.world());
    expect_no_energy_gain(b, "phi = " + std::to_string(phi));
  }
}

// ---- mu = 0 and mu = 1 --------------------------------------------------------------------

// Frictionless everywhere: no tangential force ever, so no disk ever spins (exactly 0).
TEST(Extremes, FrictionlessCellNeverSpins) {
  Simulation sim(parse_config(small_cell({{"contact", {{"mu_disk", 0.0}, {"mu_wall", 0.0}, {"mu_bump", 0.0}}}})));
  long contacts = 0;
  run_all(sim, 100, [&](const ObservableRow&) {
    for (const ContactRow& c : sim.last_record().rows) {
      ASSERT_EQ(c.ft, 0.0f);
      ++contacts;
    }
    for (double w : sim.world().d.w) ASSERT_EQ(w, 0.0);
  });
  EXPECT_GT(contacts, 1000);
  expect_inside(sim.world());
}

// mu = 1 with each tangential law: |f_t| <= mu f_n at every contact of every step of the shear
// (forces stored in single precision: 1e-6 relative), the cap is reached somewhere, and
// friction never adds energy (the balance above).
TEST(Extremes, FrictionOneRespectsTheCoulombCap) {
  for (const char* law : {"regularized", "coulomb", "spring"}) {
    Simulation sim(parse_config(small_cell({{"contact", {{"tangential_law", law}, {"mu_disk", 1.0}, {"mu_wall", 1.0}, {"mu_bump", 1.0}}}}, 0.5)));
    long at_cap = 0;
    const Balance b = shear_with_balance(sim, [&](const ObservableRow&) {
      for (const ContactRow& c : sim.last_record().rows) {
        ASSERT_LE(std::abs(c.ft), c.fn * (1 + 1e-6) + 1e-12) << law << " at t = " << sim.world().t;
        at_cap += std::abs(c.ft) > 0.999 * c.fn && c.fn > 0;
      }
    });
    EXPECT_GT(at_cap, 0) << law << ": no contact ever slid";
    expect_no_energy_gain(b, law);
    expect_inside(sim.world());
  }
}

// ---- mu_bottom = 1e-2 ---------------------------------------------------------------------

// 500 times the paper's bottom friction decelerates a disk at mu g = 0.098 m/s^2: 0.01 m/s
// stops in 0.102 s, and the disk stays stopped, never reversing.
TEST(Extremes, StrongBottomFrictionStopsADiskInV0OverMuG) {
  nlohmann::json cfg = particles_config({{0, 0, 0.01}}, nlohmann::json::object(), 0.5);
  cfg["bottom_friction"] = {{"mu", 1e-2}};
  Simulation sim(parse_config(cfg));
  World& w = sim.world();
  sim.init();
  double t_stop = -1;
  while (w.t < 0.5) {
    sim.advance(1);
    ASSERT_GE(w.d.vx[0], 0.0) << "reversed at t = " << w.t;
    if (t_stop < 0 && w.d.vx[0] < 1e-6) t_stop = w.t;  // 1e-4 of the start speed
  }
  const double analytic = 0.01 / (1e-2 * 9.81);
  EXPECT_NEAR(t_stop, analytic, 0.01 * analytic);
  EXPECT_LT(w.d.vx[0], 1e-6);
  EXPECT_EQ(w.d.vy[0], 0.0);
}

// In the cell the same friction is stable and only dissipates: the balance of the shear phase
// holds, and the rings have to do more work against it than without (the same cell at
// mu_bottom = 0). (It does not freeze the packing: the wheel's friction on the compressed
// packing, ~0.5 N, exceeds the bottom friction of all disks, 0.01 N, so much of it turns.)
TEST(Extremes, StrongBottomFrictionCellIsStableAndDissipates) {
  Simulation sim(parse_config(small_cell({{"bottom_friction", {{"mu", 1e-2}}}}, 0.5)));
  const Balance b = shear_with_balance(sim);
  expect_inside(sim.world());
  expect_no_energy_gain(b, "mu_bottom = 1e-2");
  Simulation free_(parse_config(small_cell(nlohmann::json::object(), 0.5)));
  const Balance f = shear_with_balance(free_);
  EXPECT_GT(b.work, f.work) << "bottom friction should cost the ring work";
}

// ---- omega 100 times the paper's (inertial regime) ----------------------------------------

// The paper's cell at omega = 10 s^-1 (wall at 1.03 m/s, 100x): half a revolution of shear
// runs stable, overlaps stay below a fifth of a radius (measured 0.12), the disks never gain
// more energy than the ring gives, the mean tangential velocity falls off from the wall and
// stays below the wall's, and nothing leaves the cell.
TEST(Extremes, InertialRegimeHundredTimesThePapersOmega) {
  nlohmann::json cfg = {{"walls", {{"inner", {{"omega", 10.0}}}}},
                        {"protocol", {{"compression_rate", 0.05}, {"relax_time", 0.2}, {"shear_time", 0.3}}},
                        {"output", {{"snapshots", {{"count", 0}}}, {"progress_interval", 1e6}}}};
  Simulation sim(parse_config(cfg));
  const Balance b = shear_with_balance(sim);
  const World& w = sim.world();
  expect_inside(w);
  expect_no_energy_gain(b, "omega = 10");
  EXPECT_LT(b.max_overlap, 0.2 * w.min_radius);
  const double d = small_diameter(w.cfg), v_wall = 10.0 * w.cfg.inner.radius;
  double band[3] = {0, 0, 0};
  int count[3] = {0, 0, 0};
  for (std::size_t i = 0; i < w.d.n; ++i) {
    const double r = std::hypot(w.d.x[i], w.d.y[i]), x = (r - w.cfg.inner.radius) / d;
    const double vt = (w.d.x[i] * w.d.vy[i] - w.d.y[i] * w.d.vx[i]) / r / v_wall;
    const int b = x < 1 ? 0 : x < 3 ? 1 : x > 8 ? 2 : -1;
    if (b >= 0) band[b] += vt, ++count[b];
  }
  for (int b = 0; b < 3; ++b) band[b] /= count[b];
  EXPECT_GT(band[0], 0.05);
  EXPECT_LT(band[0], 1.0);
  EXPECT_GT(band[0], band[1]);
  EXPECT_GT(band[1], band[2]);
}

// ---- size ratio 1:3 -------------------------------------------------------------------------

// Disks of 7.42 and 22.26 mm (weights scaled with the area): the small-large head-on collision
// matches the exact law for its own reduced mass, and the cell runs with nothing escaping and
// no energy gained. (Compressed at 0.05 m/s, five times the paper's rate, this cell jams at
// the outer ring and stops with exit 3, the ring being position-controlled: it is compressed
// at the paper's 0.01 m/s here.)
TEST(Extremes, SizeRatioOneToThree) {
  const nlohmann::json species = nlohmann::json::array(
      {{{"name", "small"}, {"diameter", 7.42e-3}, {"weight", 0.0036}, {"count", 180}},
       {{"name", "large"}, {"diameter", 22.26e-3}, {"weight", 0.0324}, {"count", 20}}});
  const ScanResult r = scan({{"species", species}}, kSmallRadius, 3 * kSmallRadius, 0, 1);
  EXPECT_LT(r.e_max, 0.03);
  EXPECT_LT(r.t_max, 0.005);
  Simulation sim(parse_config(small_cell({{"species", species},
                                          {"fill", {{"phi", 0.80}, {"phi_definition", "geometric"}}},
                                          {"protocol", {{"compression_rate", 0.01}}}}, 0.5)));
  const Balance b = shear_with_balance(sim);
  expect_inside(sim.world());
  expect_no_energy_gain(b, "1:3");
  EXPECT_LT(b.max_overlap, 0.25 * sim.world().min_radius);
}

// dt resolves the shortest contact, whichever species is listed first: with the large disks
// first, t_c/dt = 60 still holds for two small disks (it was 21 when dt came from species 0's
// pair: a 1:3 ratio in diameter is 9 in mass, 3 in t_c). In a particles scene an explicitly
// light particle sets it.
TEST(Extremes, TimeStepResolvesTheLightestPairInAnyOrder) {
  const nlohmann::json small = {{"name", "small"}, {"diameter", 7.42e-3}, {"weight", 0.0036}, {"count", 180}};
  const nlohmann::json large = {{"name", "large"}, {"diameter", 22.26e-3}, {"weight", 0.0324}, {"count", 20}};
  const Config a = parse_config(small_cell({{"species", {small, large}}}));
  const Config b = parse_config(small_cell({{"species", {large, small}}}));
  EXPECT_DOUBLE_EQ(a.dt, b.dt);
  const double tc_small = a.derived["pairs"]["small-small"]["t_c"].get<double>();
  EXPECT_NEAR(tc_small / b.dt, 60.0, 1e-9);
  EXPECT_EQ(b.derived["tc_over_dt_pair"], "small-small");

  nlohmann::json light = particles_config({{-0.01, 0}, {0.01, 0}}, {{"tangential_law", "none"}}, 0.1);
  light["particles"][0]["mass"] = kSmallMass / 4;
  const Config c = parse_config(light);
  const Collision lin = LinearSpring::oscillator(352.1, 0.19, kSmallMass / 4 * kSmallMass / (kSmallMass / 4 + kSmallMass));
  EXPECT_NEAR(c.dt, lin.t_c / 60, 1e-15);
  EXPECT_EQ(c.derived["tc_over_dt_pair"], "particles[0]-particles[1]");
}

// ---- disks started overlapping --------------------------------------------------------------

// Reference: the overlap ODE m x'' = -f(x, x') of the paper's law from x0 at rest, to x = 0,
// by RK4 with 1e5 steps per contact time. Returns the separation speed.
double exact_release(double k, double g, double m, double x0) {
  double x = x0, v = 0;
  const double h = std::sqrt(m / k) * M_PI / 1e5;
  auto acc = [&](double xx, double vv) {
    const double total = k * xx + g * vv;
    return -(total < 0 ? k * xx : total) / m;
  };
  while (x > 0) {
    const double a1 = acc(x, v), b1 = v;
    const double a2 = acc(x + 0.5 * h * b1, v + 0.5 * h * a1), b2 = v + 0.5 * h * a1;
    const double a3 = acc(x + 0.5 * h * b2, v + 0.5 * h * a2), b3 = v + 0.5 * h * a2;
    const double a4 = acc(x + h * b3, v + h * a3), b4 = v + h * a3;
    x += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
    v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  return -v;
}

// Two disks at rest overlapping by a tenth of a radius push apart: their separation speed is
// the exact one of the law (measured: Verlet +0.43%, Gear +0.47%, Euler +1.75%, first order in
// the velocities) and below the undamped bound sqrt(k / m) x0.
TEST(Extremes, DisksStartedOverlappingSeparateAtTheExactSpeed) {
  const double x0 = 0.1 * kSmallRadius, half = kSmallRadius - x0 / 2;
  for (const char* integ : {"verlet", "gear", "euler"}) {
    nlohmann::json cfg = particles_config({{-half, 0}, {half, 0}}, {{"tangential_law", "none"}}, 0.01);
    cfg["numerics"] = {{"integrator", integ}};
    Simulation sim(parse_config(cfg));
    World& w = sim.world();
    sim.init();
    sim.advance(static_cast<long>(0.01 / w.dt));
    const double m = kSmallMass / 2, speed = w.d.vx[1] - w.d.vx[0];
    const double exact = exact_release(w.cfg.contact.k_n, w.cfg.contact.gamma_n, m, x0);
    EXPECT_NEAR(speed / exact, 1.0, std::string(integ) == "euler" ? 0.03 : 0.01) << integ;
    EXPECT_LT(speed, std::sqrt(w.cfg.contact.k_n / m) * x0) << integ;
  }
}

// Started overlapping beyond max_overlap_fraction: stopped before it writes anything.
TEST(Extremes, DisksStartedOverlappingBeyondTheBoundAreStopped) {
  const double x0 = 0.6 * kSmallRadius, half = kSmallRadius - x0 / 2;
  const Cli r = run_cli(particles_config({{-half, 0}, {half, 0}}, {{"tangential_law", "none"}}, 0.01), "overlapping");
  EXPECT_TRUE(r.status == 2 || r.status == 3) << r.status << ": " << r.err;
  EXPECT_NE(r.err.find("start overlapping"), std::string::npos) << r.err;
  EXPECT_FALSE(r.any_file);
}
