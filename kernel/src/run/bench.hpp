// `shearcell bench`: the reference cell (2911 disks, Table II, mu_bottom = 2e-5), compressed
// and sheared for `warm` seconds, then `steps` steps of shear timed on one thread.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace shearcell {

struct BenchResult {
  double ns_per_particle_step;
  double contacts_per_disk;
  long rebuilds;
  long steps;
  std::size_t disks;
};

nlohmann::json bench_config();
BenchResult run_bench(const nlohmann::json& config, double warm_shear_seconds, long steps, bool verbose);

}  // namespace shearcell
