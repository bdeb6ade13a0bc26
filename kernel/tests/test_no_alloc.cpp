// The time loop must not touch the heap: tables and buffers are reserved before it starts.
// Counted with a replacement operator new for this test binary.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "io/config.hpp"
#include "run/simulation.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// Every form that can pair with the plain delete is replaced too: a nothrow new left to the
// runtime (std::stable_sort's buffer) freed by this delete is a mismatch under AddressSanitizer.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (g_counting) ++g_allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace shearcell;

TEST(TimeLoop, TheCounterSeesAllocations) {
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<double>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 2);
}

TEST(TimeLoop, StepsWithoutHeapAllocation) {
  for (const char* law : {"regularized", "spring"}) {
    const nlohmann::json cfg = {
        {"species", {{{"count", 140}}, {{"count", 20}}}},
        {"walls", {{"inner", {{"radius", 0.05}, {"omega", 0.5}}}, {"outer", {{"radius", 0.09}}}}},
        {"contact", {{"tangential_law", law}, {"alpha", 0.5}}},
        {"bottom_friction", {{"mu", 2e-5}}},
        {"protocol", {{"compression_rate", 0.02}, {"relax_time", 0.2}, {"shear_time", 2.0}}},
        {"output", {{"snapshots", {{"count", 0}}}}}};
    Simulation sim(parse_config(cfg));
    sim.init();
    sim.advance(2000);
    const long builds = sim.world().search.builds();
    g_allocations = 0;
    g_counting = true;
    sim.advance(40000);  // compression and shear, with table rebuilds
    g_counting = false;
    EXPECT_GT(sim.world().search.builds(), builds + 5) << law << ": the span should include rebuilds";
    EXPECT_EQ(g_allocations.load(), 0) << law << ": heap allocations inside the time loop";
  }
}

// A scene that moves its rings every step does so without allocating (the oscillating scene's
// strain path reads its period in the time loop).
TEST(TimeLoop, OscillatingRingsStepWithoutHeapAllocation) {
  const nlohmann::json cfg = {
      {"scene", "oscillating"},
      {"species", {{{"count", 140}}, {{"count", 20}}}},
      {"walls", {{"inner", {{"radius", 0.05}, {"omega", 0.5}}}, {"outer", {{"radius", 0.09}}}}},
      {"protocol", {{"compression_rate", 0.02}, {"relax_time", 0.2}}},
      {"oscillating", {{"period", 0.5}, {"cycles", 4}}},
      {"output", {{"snapshots", {{"count", 0}}}}}};
  Simulation sim(parse_config(cfg));
  sim.init();
  const double shear_start = sim.world().cfg.derived.at("measured_start");
  sim.advance(static_cast<long>(shear_start / sim.world().dt) + 10);
  g_allocations = 0;
  g_counting = true;
  sim.advance(20000);  // the rings oscillating
  g_counting = false;
  EXPECT_GT(sim.world().t, shear_start);
  EXPECT_EQ(g_allocations.load(), 0) << "heap allocations inside the time loop";
}
