// The near list (numerics.near_skin) is a subset of the Verlet table that the force pass
// evaluates; it must never miss a contact between its refreshes. Entries outside it add
// exactly zero, so a run with a thin near list must give the same trajectory, bit for bit,
// as one that evaluates the whole table (near_skin = skin), through many refreshes and
// rebuilds of a dense packing sheared by a rough rotating ring, for the default law and
// for the spring law, whose history must follow its entries.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "helpers.hpp"
#include "io/config.hpp"

using namespace shearcell;
using namespace shearcell::testing;

namespace {

struct Outcome {
  std::vector<double> x, y, vx;
  long builds, compactions;
};

Outcome run(double near_fraction, const nlohmann::json& contact) {
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(0, 1);
  const double rin = 0.03, rout = 0.09;
  std::vector<Disk> disks;
  for (int k = 0; k < 4000 && disks.size() < 260; ++k) {
    const double r = rin + 0.005 + (rout - rin - 0.01) * u(g), phi = 2 * M_PI * u(g);
    const Disk d{r * std::cos(phi), r * std::sin(phi), 0.02 * (u(g) - 0.5), 0.02 * (u(g) - 0.5), u(g) - 0.5,
                 (u(g) < 0.8 ? 7.42e-3 : 8.99e-3) / 2};
    bool ok = true;
    for (const Disk& e : disks) ok = ok && std::hypot(d.x - e.x, d.y - e.y) > 0.95 * (d.radius + e.radius);
    if (ok) disks.push_back(d);
  }
  nlohmann::json cfg = particles_config(disks, contact, 2.0);
  cfg["walls"] = {{"enabled", true},
                  {"inner", {{"radius", rin}, {"omega", 3.0}}},
                  {"outer", {{"radius", rout}, {"omega", 0.0}}}};
  const double skin = 3e-4;
  cfg["numerics"] = {{"skin", skin}, {"near_skin", near_fraction * skin}};
  Simulation sim(parse_config(cfg));
  sim.init();
  sim.advance(20000);
  const World& w = sim.world();
  return {w.d.x, w.d.y, w.d.vx, w.search.builds(), w.search.compactions()};
}

void expect_same_trajectory(const nlohmann::json& contact) {
  const Outcome thin = run(1.0 / 40, contact), whole = run(1.0, contact);
  EXPECT_GT(thin.compactions, 10 * thin.builds) << "the thin list should be refreshed many times between rebuilds";
  EXPECT_GT(thin.builds, 5) << "the span should include rebuilds";
  EXPECT_EQ(thin.builds, whole.builds);
  ASSERT_EQ(thin.x.size(), whole.x.size());
  EXPECT_EQ(std::memcmp(thin.x.data(), whole.x.data(), thin.x.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(thin.y.data(), whole.y.data(), thin.y.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(thin.vx.data(), whole.vx.data(), thin.vx.size() * sizeof(double)), 0);
}

}  // namespace

TEST(NearList, ThinListGivesTheTrajectoryOfTheWholeTable) { expect_same_trajectory(nlohmann::json::object()); }

// With Eq. 5 springs the elongations move between the list and the table at every refresh
// and rebuild; none may be lost.
TEST(NearList, SpringHistorySurvivesRefreshesAndRebuilds) {
  expect_same_trajectory({{"tangential_law", "spring"}, {"alpha", 0.5}});
}
