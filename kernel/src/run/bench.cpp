#include "run/bench.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "run/simulation.hpp"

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
  const long builds0 = w.search.builds(), compactions0 = w.search.compactions();
  // Thread CPU time, not wall time: on a shared machine another process's time slices
  // must not count as ours. Both are printed.
  timespec c0{}, c1{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
  const double s = double(c1.tv_sec - c0.tv_sec) + 1e-9 * double(c1.tv_nsec - c0.tv_nsec);
  if (verbose) std::fprintf(stderr, "bench: %.3f s cpu, %.3f s wall\n", s, wall);
  long contacts = 0;
  for (std::size_t i = 0; i < w.d.n; ++i)
    for (std::int32_t k = w.table.start[i]; k < w.table.start[i + 1]; ++k) {
      const std::int32_t q = w.table.nbr[k];
      const double sum = w.d.radius[i] + w.d.radius[q];
      if (std::hypot(w.d.x[q] - w.d.x[i], w.d.y[q] - w.d.y[i]) < sum) ++contacts;
    }
  if (verbose)
    std::fprintf(stderr,
                 "bench: table %.2f disk and %.2f bump entries per disk (%.2f in the force pass), %zu/%zu wall "
                 "candidates, %ld near-list refreshes\n",
                 double(w.table.nbr.size()) / w.d.n, double(w.table.bnbr.size()) / w.d.n,
                 double(w.table.pass_j.size()) / w.d.n, w.table.win.size(), w.table.wout.size(),
                 w.search.compactions() - compactions0);
  return {s * 1e9 / (double(steps) * w.d.n), 2.0 * contacts / w.d.n, w.search.builds() - builds0, steps, w.d.n};
}

}  // namespace shearcell
