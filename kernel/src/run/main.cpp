// shearcell command line: run, validate, bench.
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "io/keys.hpp"
#include "run/bench.hpp"
#include "run/simulation.hpp"

using namespace shearcell;

namespace {

const char* kUsage = R"(shearcell - 2-D shear cell DEM (Schoellmann, PRE 59, 889 (1999))

usage:
  shearcell run CONFIG.json -o OUT.h5 [--resume] [--quiet] [--stop-at T]
  shearcell validate CONFIG.json      print the resolved config and derived t_c, e_n
  shearcell bench [--steps N] [--warm T] [--config CONFIG.json]
  shearcell schema [--yaml | --json | --markdown]   the config keys (default --yaml)
  shearcell --version | --help

run writes OUT.h5 (H5MD, docs/data-format.md) only when the run is complete; it
checkpoints to OUT.h5.ckpt every output.checkpoint_interval simulated seconds and on
SIGINT/SIGTERM; --resume continues from the checkpoint. --stop-at T acts as an
interruption at simulated time T (for tests).
Exit codes: 0 ok, 1 internal error, 2 invalid input, 3 unstable run, 130 interrupted.
Config keys: docs/config.md.
)";

int usage_error(const std::string& m) {
  std::cerr << "shearcell: " << m << "\n(run 'shearcell --help')\n";
  return kBadInput;
}

int cmd_run(const std::vector<std::string>& a) {
  std::string config, out;
  RunOptions o;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == "-o" && i + 1 < a.size()) out = a[++i];
    else if (a[i] == "--resume") o.resume = true;
    else if (a[i] == "--quiet") o.progress = false;
    else if (a[i] == "--stop-at" && i + 1 < a.size()) o.stop_at = std::atof(a[++i].c_str());
    else if (config.empty() && a[i][0] != '-') config = a[i];
    else return usage_error("run: unexpected argument '" + a[i] + "'");
  }
  if (config.empty()) return usage_error("run: missing CONFIG.json");
  if (out.empty()) return usage_error("run: missing -o OUT.h5");
  o.out_path = out;
  Simulation sim(load_config(config));
  try {
    return sim.run(o);
  } catch (const UnstableError& e) {
    std::remove((out + ".partial").c_str());
    std::remove((out + ".ckpt").c_str());
    std::remove((out + ".ckpt.data").c_str());
    std::cerr << "shearcell: " << e.what() << "\n";
    return kUnstable;
  }
}

int cmd_validate(const std::vector<std::string>& a) {
  if (a.size() != 1) return usage_error("validate: expected one CONFIG.json");
  const Config c = load_config(a[0]);
  nlohmann::json j = c.resolved;
  j["derived"] = c.derived;
  std::cout << j.dump(2) << "\n";
  return kOk;
}

// The key table as the workflow's JSON Schema (YAML or JSON) or docs/config.md's tables.
int cmd_schema(const std::vector<std::string>& a) {
  const std::string f = a.empty() ? "--yaml" : a[0];
  if (a.size() > 1) return usage_error("schema: expected at most one of --yaml, --json, --markdown");
  if (f == "--yaml") std::cout << keys_schema_yaml();
  else if (f == "--json") std::cout << keys_schema().dump(2) << "\n";
  else if (f == "--markdown") std::cout << keys_markdown();
  else return usage_error("schema: unexpected argument '" + f + "'");
  return kOk;
}

int cmd_bench(const std::vector<std::string>& a) {
  long steps = 40000;
  double warm = 1.0;
  nlohmann::json cfg = bench_config();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == "--steps" && i + 1 < a.size()) steps = std::atol(a[++i].c_str());
    else if (a[i] == "--warm" && i + 1 < a.size()) warm = std::atof(a[++i].c_str());
    else if (a[i] == "--config" && i + 1 < a.size()) {
      std::ifstream in(a[++i]);
      if (!in) return usage_error("bench: cannot open " + a[i]);
      cfg = nlohmann::json::parse(in);
    } else return usage_error("bench: unexpected argument '" + a[i] + "'");
  }
  if (steps < 1) return usage_error("bench: --steps must be >= 1");
  const BenchResult r = run_bench(cfg, warm, steps, true);
  std::cout << "disks " << r.disks << "\n"
            << "steps " << r.steps << "\n"
            << "contacts_per_disk " << r.contacts_per_disk << "\n"
            << "table_rebuilds " << r.rebuilds << "\n"
            << "ns_per_particle_step " << r.ns_per_particle_step << "\n";
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return args.empty() ? kBadInput : kOk;
  }
  if (args[0] == "--version") {
    std::cout << "shearcell " << git_revision() << "\n";
    return kOk;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  try {
    if (cmd == "run") return cmd_run(args);
    if (cmd == "validate") return cmd_validate(args);
    if (cmd == "bench") return cmd_bench(args);
    if (cmd == "schema") return cmd_schema(args);
    return usage_error("unknown command '" + cmd + "'");
  } catch (const ConfigError& e) {
    std::cerr << "shearcell: invalid input: " << e.what() << "\n";
    return kBadInput;
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "shearcell: invalid input: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "shearcell: error: " << e.what() << "\n";
    return 1;
  }
}
