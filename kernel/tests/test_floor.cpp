// The bench's floor (Stepper::floor_steps) times the essential step alone. It is only a floor
// of the kernel's step if it is that step: the same ring motion, search, forces and
// integration, bit for bit, with the checks left out and nothing else.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "helpers.hpp"
#include "io/config.hpp"
#include "run/simulation.hpp"

using namespace shearcell;
using namespace shearcell::testing;

namespace {

// Runs `cfg` through its whole schedule twice, by advance() and by advance_floor(), and
// expects the same disks, bit for bit, and the same number of table rebuilds.
void expect_floor_is_the_step(const nlohmann::json& cfg, const std::string& what) {
  Simulation a(parse_config(cfg)), b(parse_config(cfg));
  a.init();
  b.init();
  const long n = a.total_steps();
  ASSERT_GT(n, 1000) << what;
  a.advance(n);
  const double search = b.advance_floor(n);
  EXPECT_GE(search, 0.0) << what;
  const Disks &da = a.world().d, &db = b.world().d;
  ASSERT_EQ(da.n, db.n);
  auto same = [&](const auto& u, const auto& v) { return std::memcmp(u.data(), v.data(), da.n * sizeof(double)) == 0; };
  EXPECT_TRUE(same(da.x, db.x) && same(da.y, db.y)) << what << ": positions differ after " << n << " steps";
  EXPECT_TRUE(same(da.vx, db.vx) && same(da.vy, db.vy) && same(da.w, db.w)) << what << ": velocities differ";
  EXPECT_EQ(a.world().search.builds(), b.world().search.builds()) << what;
  EXPECT_EQ(a.world().step, b.world().step) << what;
  EXPECT_GT(a.world().search.builds(), 1) << what << ": the run must rebuild its table for the test to mean anything";
}

}  // namespace

TEST(Floor, IsTheStepWithoutItsChecks) {
  expect_floor_is_the_step(spring_cell(1), "spring law, one thread");
  nlohmann::json eq4 = spring_cell(1);
  eq4["contact"].erase("tangential_law");
  expect_floor_is_the_step(eq4, "the reference law (Eq. 4)");
  expect_floor_is_the_step(spring_cell(2), "spring law, two threads");
}

TEST(Floor, FollowsThePreparationLawIntoTheShear) {
  nlohmann::json c = spring_cell(1);
  c["protocol"]["preparation_tangential_law"] = "coulomb";
  expect_floor_is_the_step(c, "Coulomb preparation, spring shear");
}
