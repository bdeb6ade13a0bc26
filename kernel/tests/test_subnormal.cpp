// A packing at rest must not run on subnormal numbers (docs/speed.md).
//
// Below v_reg the regularised bottom friction multiplies a resting disk's velocity by
// (1 - mu_b g dt / v_reg) each step, so the velocity decays geometrically into the
// subnormal range and, without flush-to-zero, stays there (the product of a subnormal and
// 1 - 8e-4 rounds back to itself), where every operation on it is slow. The stepper runs
// with FTZ/DAZ: the decay stops at a normal number instead (the step's change underflows).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "files.hpp"
#include "helpers.hpp"
#include "base/flush_subnormals.hpp"
#include "io/config.hpp"
#include "run/simulation.hpp"
#include "run_options.hpp"

using namespace shearcell;
using namespace shearcell::testing;
namespace fs = std::filesystem;

namespace {

// Four free disks on the bottom, far apart, sliding below v_reg: the decay rate is
// mu_b g / v_reg = 19.6 s-1, so 1e-6 m/s reaches 2.2e-308 m/s after 35 s.
nlohmann::json resting_disks(double time) {
  std::vector<Disk> disks = {{0.0, 0.0, 1e-6, 0.0}, {0.05, 0.0, 0.0, -7e-7}, {0.0, 0.05, 3e-7, 4e-7},
                             {0.05, 0.05, -5e-7, 2e-7, 1e-3}};
  nlohmann::json j = particles_config(disks, {{"tangential_law", "regularized"}}, time);
  j["bottom_friction"] = {{"mu", 2e-5}};
  return j;
}

int count_subnormal(const std::vector<double>& v) {
  int n = 0;
  for (double x : v) n += std::fpclassify(x) == FP_SUBNORMAL;
  return n;
}

}  // namespace

TEST(Subnormal, RestingDisksNeverGoSubnormal) {
  Simulation sim(parse_config(resting_disks(60.0)));
  sim.init();
  const World& w = sim.world();
  const long steps = std::lround(60.0 / w.dt);
  // Part way: the disks still move, at normal (tiny) speeds.
  sim.advance(steps / 6);
  for (std::size_t i = 0; i < w.d.n; ++i) EXPECT_NE(w.d.vx[i] + w.d.vy[i], 0.0) << "disk " << i;
  sim.advance(steps - steps / 6);
  const Disks& d = w.d;
  for (const auto* v : {&d.vx, &d.vy, &d.ux, &d.uy, &d.fx, &d.fy}) EXPECT_EQ(count_subnormal(*v), 0);
  // The decay ends where the change per step, dt a, would fall below the smallest normal
  // number (it is flushed to zero): near 3e-305 m/s, a normal number that then stays put.
  for (std::size_t i = 0; i < d.n; ++i) {
    EXPECT_LT(std::hypot(d.vx[i], d.vy[i]), 1e-300) << "disk " << i << " should have decayed";
    EXPECT_TRUE(std::isnormal(d.vx[i]) || d.vx[i] == 0.0) << "disk " << i << ": " << d.vx[i];
  }
  // Nothing acts on the spin of a free disk: it keeps it (a normal number).
  EXPECT_EQ(d.w[3], 1e-3);
}

TEST(Subnormal, TheCallersFloatingPointModeIsRestored) {
  Simulation sim(parse_config(resting_disks(1.0)));
  const bool before = FlushSubnormals::active();
  sim.init();
  sim.advance(100);
  EXPECT_EQ(FlushSubnormals::active(), before);
  // Outside the time step subnormals are still numbers (IEEE default).
  volatile double tiny = 1e-300;
  EXPECT_GT(tiny * 1e-10, 0.0);
#if defined(SHEARCELL_HAVE_MXCSR)
  {
    const FlushSubnormals ftz;
    EXPECT_TRUE(FlushSubnormals::active());
    EXPECT_EQ(tiny * 1e-10, 0.0);
  }
  EXPECT_FALSE(FlushSubnormals::active());
#endif
}

TEST(Subnormal, ResumeAcrossTheFlushIsBitIdentical) {
  const fs::path dir = fs::temp_directory_path() / "shearcell_subnormal_resume";
  fs::create_directories(dir);
  const std::string a = (dir / "straight.h5").string(), b = (dir / "resumed.h5").string();
  nlohmann::json j = resting_disks(50.0);
  j["output"]["snapshots"] = {{"start", 5.0}, {"interval", 10.0}, {"count", 5}};
  j["output"]["checkpoint_interval"] = 7.0;
  {
    Simulation sim(parse_config(j));
    ASSERT_EQ(sim.run(straight_run(a)), kOk);
  }
  {
    Simulation sim(parse_config(j));
    ASSERT_EQ(sim.run(stopped_at(b, 33.0)), kInterrupted);  // just before the disks stop
  }
  {
    Simulation sim(parse_config(j));
    ASSERT_EQ(sim.run(resumed(b)), kOk);
  }
  const std::string fa = slurp(a), fb = slurp(b);
  ASSERT_GT(fa.size(), 1000u);
  EXPECT_TRUE(fa == fb) << "resumed file differs from the uninterrupted one";
  fs::remove_all(dir);
}
