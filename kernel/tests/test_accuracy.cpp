// Accuracy of each integrator on the head-on collision, over where the contact starts within
// a step (collision_scan.hpp): the largest error over kPhases contact phases against the
// exact solution of the law in use (docs/accuracy.md; the workflow's `tradeoff` target
// measures the same over the whole sweep).
#include "collision_scan.hpp"

using namespace shearcell;
using namespace shearcell::testing;

// Gear's corrector must use the 5-value constants (19/90, 3/4, 1, 1/2, 1/12; 19/90 rather
// than 19/120 because the dashpot and friction depend on velocity). The 6-value set
// (3/16, 251/360, 1, 11/18, 1/6) applied to the 5-value predictor, as before this test, gave
// e_n 31% high at t_c/dt = 20 and 66% high at 10 (a dissipative contact returning more
// energy than a correct one, e_n > 1 at t_c/dt <= 8). Measured with the right constants:
// 3.3% at 20, 2.3% at 60.
TEST(IntegratorAccuracy, GearMatchesTheExactCollisionAtTcOverDt20) {
  const ScanResult e = scan(20, "gear");
  EXPECT_LT(e.e_max, 0.05) << "largest e_n error over " << kPhases << " contact phases";
  EXPECT_LT(e.t_max, 0.015) << "largest t_c error";
}

// At the paper's t_c/dt = 60 every integrator is within 2.5% in e_n over all phases
// (measured: Verlet 2.4%, Gear 2.3%, Euler 2.1%); t_c within 0.4% (Verlet, Gear) and 1.3%
// (Euler, first order in the velocities).
TEST(IntegratorAccuracy, EveryIntegratorAtThePapersStepOverAllPhases) {
  for (const char* integ : {"verlet", "gear", "euler"}) {
    const ScanResult e = scan(60, integ);
    EXPECT_LT(e.e_max, 0.03) << integ;
    EXPECT_LT(e.t_max, std::string(integ) == "euler" ? 0.015 : 0.005) << integ;
  }
}

// The error is first order in dt: at t_c/dt = 200 the largest e_n error is a third or less
// of that at 60 (measured 0.86% vs 2.4% for Verlet), and its mean over phases (the bias a
// packing, whose contacts start at random phases, sees) is smaller still.
TEST(IntegratorAccuracy, ErrorShrinksWithTheStep) {
  for (const char* integ : {"verlet", "gear", "euler"}) {
    const ScanResult coarse = scan(60, integ), fine = scan(200, integ);
    EXPECT_LT(fine.e_max, 0.45 * coarse.e_max) << integ;
    EXPECT_LT(fine.e_max, 0.01) << integ;
    EXPECT_LT(std::abs(fine.e_mean), 0.004) << integ;
  }
}
