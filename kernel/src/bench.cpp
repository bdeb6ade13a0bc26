#include "bench.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "simulation.hpp"

namespace shearcell {

nlohmann::json bench_config() {
  return {{"bottom_friction", {{"mu", 2e-5}}},
          {"protocol", {{"relax_time", 1.0}, {"shear_time", 600.0}}},
          {"output", {{"snapshots", {{"count", 0}}}}}};
}

BenchResult run_bench(const nlohmann::json& j, double warm, long steps, bool verbose) {
  Simulation sim(parse_config(j));
  World& w = sim.world();
  sim.init();
  const long prep = std::lround((sim.schedule().shear_start + warm) / w.dt);
  if (verbose) std::fprintf(stderr, "bench: %zu disks, preparing %ld steps (compression, relaxation, %.1f s shear)\n", w.d.n, prep, warm);
  sim.advance(prep);
  const long builds0 = w.search.builds();
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(steps);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  long contacts = 0;
  for (std::size_t i = 0; i < w.d.n; ++i)
    for (std::int32_t k = w.table.start[i]; k < w.table.start[i + 1]; ++k) {
      const std::int32_t q = w.table.nbr[k];
      const double sum = w.d.radius[i] + w.d.radius[q];
      if (std::hypot(w.d.x[q] - w.d.x[i], w.d.y[q] - w.d.y[i]) < sum) ++contacts;
    }
  return {s * 1e9 / (double(steps) * w.d.n), 2.0 * contacts / w.d.n, w.search.builds() - builds0, steps, w.d.n};
}

}  // namespace shearcell
