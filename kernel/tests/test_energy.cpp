// Energy: elastic, frictionless disks in a smooth ring conserve it; friction only removes it.
#include <gtest/gtest.h>

#include <random>

#include "helpers.hpp"
#include "io/config.hpp"

using namespace shearcell;
using namespace shearcell::testing;

namespace {

// A dilute gas of disks inside a smooth ring (no bumps): frequent disk-disk and wall hits.
nlohmann::json gas(nlohmann::json contact, int n, double speed, unsigned seed, double R = 0.03) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Disk> disks;
  while (static_cast<int>(disks.size()) < n) {
    const double x = R * u(g), y = R * u(g);
    if (std::hypot(x, y) < 0.012 || std::hypot(x, y) > R) continue;
    bool free = true;
    for (const Disk& d : disks) free = free && std::hypot(d.x - x, d.y - y) > 2.2 * kSmallRadius;
    if (!free) continue;
    const double a = M_PI * u(g);
    disks.push_back({x, y, speed * std::cos(a), speed * std::sin(a), 0});
  }
  nlohmann::json cfg = particles_config(disks, contact, 100);
  cfg["walls"] = {{"enabled", true},
                  {"inner", {{"radius", 0.005}, {"omega", 0}, {"bump_radius", 0}}},
                  {"outer", {{"radius", R + 0.006}, {"omega", 0}, {"bump_radius", 0}}}};
  return cfg;
}

double total(const ObservableRow& o) { return o[0] + o[1] + o[2]; }

}  // namespace

TEST(Energy, ConservedWithoutDampingOrFrictionOver1000Collisions) {
  Simulation sim(parse_config(gas({{"gamma_n", 0.0}, {"tangential_law", "none"}, {"mu_wall", 0.0}}, 100, 0.05, 3, 0.06)));
  sim.init();
  const double e0 = total(sim.observe());
  long collisions = 0, prev_contacts = 0, steps = 0;
  double worst = 0;
  while (collisions < 1000 && steps < 5000000) {
    const ObservableRow o = sim.observe();  // one recorded step
    ++steps;
    const long contacts = static_cast<long>(o[5]);
    if (contacts > prev_contacts) collisions += contacts - prev_contacts;
    prev_contacts = contacts;
    if (steps % 1000 == 0) worst = std::max(worst, std::abs(total(o) / e0 - 1));
  }
  ASSERT_GE(collisions, 1000);
  // Compare contact-free instants, where the energy is all kinetic and exact.
  ObservableRow end = sim.observe();
  while (end[5] > 0) end = sim.observe();
  const double drift = std::abs(total(end) / e0 - 1);
  EXPECT_LT(drift, 1e-4) << "relative energy drift after " << collisions << " collisions";
  EXPECT_LT(worst, 1e-3) << "largest excursion (energy during contacts is O(dt^2))";
}

TEST(Energy, FrictionNeverAddsEnergy) {
  for (const char* law : {"regularized", "coulomb"}) {
    Simulation sim(parse_config(gas({{"gamma_n", 0.0}, {"tangential_law", law}, {"mu_disk", 0.44}}, 24, 0.05, 5)));
    sim.init();
    double prev = total(sim.observe());
    const double e0 = prev;
    for (int k = 0; k < 2000; ++k) {
      sim.advance(249);
      const double e = total(sim.observe());
      // Energy inside a contact is off by O((dt/t_c)^2) (< 1e-4 here, see the test above);
      // beyond that it must never rise above its lowest value so far.
      EXPECT_LE(e, prev + 1e-4 * e0) << law << " friction raised the energy at t = " << sim.world().t;
      prev = std::min(prev, e);
    }
    EXPECT_LT(prev, e0) << law << ": friction should dissipate something";
  }
}
