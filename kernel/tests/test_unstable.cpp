// Unstable or unphysical runs stop (UnstableError, exit 3) instead of writing a result:
// a NaN or infinity in any position, velocity or spin; a disk moving more than half the
// overlap bound in one step (two disks passing through each other). Physical runs are
// untouched by the checks.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "helpers.hpp"
#include "io/config.hpp"
#include "run/simulation.hpp"
#include "run_options.hpp"

using namespace shearcell;
using namespace shearcell::testing;
namespace fs = std::filesystem;

namespace {

// Two small disks approaching head-on at speed v each, 1 mm apart at the start.
nlohmann::json head_on(double v, double time = 0.02) {
  const double gap = 1e-3, x = kSmallRadius + gap / 2;
  return particles_config({{-x, 0, v, 0}, {x, 0, -v, 0}}, {{"e_n", 0.5}, {"tangential_law", "none"}}, time);
}

std::string run_message(const nlohmann::json& c) {
  const fs::path out = fs::temp_directory_path() / "shearcell_unstable.h5";
  fs::remove(out);
  Simulation sim(parse_config(c));
  try {
    const int rc = sim.run(straight_run(out.string()));
    EXPECT_TRUE(fs::exists(out));
    fs::remove(out);
    return "exit " + std::to_string(rc);
  } catch (const UnstableError& e) {
    EXPECT_FALSE(fs::exists(out)) << "an unstable run must not leave a result";
    EXPECT_FALSE(fs::exists(out.string() + ".partial"));
    return e.what();
  }
}

}  // namespace

TEST(Unstable, ANonFiniteValueInAnyPositionVelocityOrSpinStopsTheRun) {
  // The reported case was a NaN in the spins only (radius 1e-300: the moment of inertia
  // underflows); the check looked at x and vx. Each component, NaN and infinity.
  for (int comp = 0; comp < 5; ++comp)
    for (double bad : {NAN, INFINITY}) {
      Simulation sim(parse_config(head_on(0.01)));
      sim.init();
      sim.advance(10);
      Disks& d = sim.world().d;
      std::vector<double>* v[] = {&d.x, &d.y, &d.vx, &d.vy, &d.w};
      (*v[comp])[1] = bad;
      try {
        sim.advance(10);
        ADD_FAILURE() << "component " << comp << " = " << bad << " not detected";
      } catch (const UnstableError& e) {
        EXPECT_NE(std::string(e.what()).find("disk 1 has a non-finite"), std::string::npos) << e.what();
      }
    }
}

TEST(Unstable, DisksPassingThroughEachOtherStopTheRun) {
  // The reported case: two disks at 1000 m/s (0.04 m per step against a 7.4 mm diameter)
  // passed through each other and the run ended with exit 0.
  const std::string m = run_message(head_on(1000, 1e-3));
  EXPECT_NE(m.find("in one step, more than half the overlap bound"), std::string::npos) << m;
  // Just above the bound per step (the step is fixed by t_c/dt): refused; a physical speed: not.
  const Config c = parse_config(head_on(0.01));
  const double bound = 0.5 * c.max_overlap_fraction * kSmallRadius;
  EXPECT_NE(run_message(head_on(1.05 * bound / c.dt)).find("more than half the overlap bound"), std::string::npos);
  EXPECT_EQ(run_message(head_on(0.01)), "exit 0");
  EXPECT_EQ(run_message(head_on(0.5 * bound / c.dt, 2e-3)).substr(0, 8), "unstable")
      << "at half the bound per step the overlap check must catch the collision (it is too fast for the contact)";
}

TEST(Unstable, TheReferenceCellRunsUnderTheChecks) {
  // The checks must not fire on a physical run: a small sheared cell with walls and bumps.
  nlohmann::json c = {{"species", {{{"count", 140}}, {{"count", 20}}}},
                      {"walls", {{"inner", {{"radius", 0.05}, {"omega", 0.5}}}, {"outer", {{"radius", 0.09}}}}},
                      {"protocol", {{"compression_rate", 0.02}, {"relax_time", 0.2}, {"shear_time", 0.5}}},
                      {"output", {{"snapshots", {{"count", 0}}}, {"progress_interval", 1e6}}}};
  EXPECT_EQ(run_message(c), "exit 0");
}
