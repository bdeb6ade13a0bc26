// shearcell command line: run, validate, verify, bench, export, schema.
#include <cerrno>
#include <cmath>
#include <csignal>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "io/json_reader.hpp"
#include "io/keys.hpp"
#include "io/os_file.hpp"
#include "io/output_path.hpp"
#include "io/result_file.hpp"
#include "io/lammps_export.hpp"
#include "run/bench.hpp"
#include "base/interrupt.hpp"
#include "run/transplant.hpp"
#include "run/simulation.hpp"

using namespace shearcell;

namespace {

// The usage of each subcommand: `shearcell CMD --help` prints its own, `shearcell --help` all.
struct Usage {
  const char* cmd;
  const char* text;
};
const Usage kUsages[] = {
    {"run", R"(shearcell run CONFIG.json -o OUT.h5 [--resume | --resume-or-start] [--quiet] [--stop-at T]
  Runs one simulation. OUT.h5 (H5MD, docs/data-format.md) is written only when the run is
  complete; the run checkpoints to OUT.h5.ckpt every output.checkpoint_interval simulated
  seconds and on SIGINT/SIGTERM (exit 130); --resume continues from the checkpoint, refusing a
  missing, damaged or foreign one; --resume-or-start resumes when the checkpoint is good and
  otherwise says why and starts afresh. --stop-at T acts as an interruption at simulated time T
  (for tests). OUT.h5 must be a regular file or not exist, not CONFIG.json itself, in a
  writable directory: checked before any step.
)"},
    {"validate", R"(shearcell validate CONFIG.json
  Prints the resolved config (every default filled in) and `derived` (t_c and e_n of each
  contact pair, dt, the step count, ...); the output is itself a valid config.
)"},
    {"verify", R"(shearcell verify FILE...
  Checks each result (OUT.h5) or checkpoint (OUT.h5.ckpt) against its SHA-256: exit 0 when
  every file is complete and undamaged, else 4, naming each bad file.
)"},
    {"bench", R"(shearcell bench [--case NAME[,NAME...]|all] [--list] [--steps N] [--repeat K] [--warm T]
                [--config CONFIG.json | --state RUN.h5 [--frame N]]
  Times --steps steps of each named case (--list names them; default: sheared) on one thread
  (two-threads: two) after preparing the reference cell (or from snapshot N of RUN.h5 with
  --state), --repeat times round-robin, and prints ns per particle-step (thread CPU time; wall
  time for two-threads).
)"},
    {"schema", R"(shearcell schema [--yaml | --json | --markdown]
  The config keys: the workflow's JSON Schema (YAML, the default, or JSON) or docs/config.md's
  tables.
)"},
    {"export", R"(shearcell export RUN.h5 [--frame N|all] [--lammps DATA] [--dump DUMP] [--forces FILE [--set KEY=VALUE]...]
  Writes snapshot N of RUN.h5 (0-based, negative from the end; default -1, the last) as a
  LAMMPS data file (atom_style sphere, 2-D: disks, then the bumps of the inner and outer ring
  as atoms) and/or a LAMMPS text dump (--frame all: every snapshot); --forces writes the
  kernel's force and torque on each disk in that state (id fx fy tz), with the run's config
  changed by --set (e.g. --set contact.normal_law=\"clamp\"). Each output is written whole
  or not at all, and is checked as run's -o is before anything is read.
)"},
};

const char* kUsageHead = "shearcell - 2-D shear cell DEM (Schoellmann, PRE 59, 889 (1999))\n\nusage:\n";
const char* kUsageTail = R"(  shearcell --version | --help

Exit codes: 0 ok, 1 internal error, 2 invalid input, 3 unstable run, 4 damaged file
(verify; a damaged checkpoint at --resume), 5 write failed (disk full, ...), 130 interrupted.
Config keys: docs/config.md.
)";

std::string usage_all() {
  std::string out = kUsageHead;
  for (const Usage& u : kUsages) out += std::string("  ") + u.text + "\n";
  return out + kUsageTail;
}

bool wants_help(const std::vector<std::string>& a) {
  return std::find(a.begin(), a.end(), "--help") != a.end() || std::find(a.begin(), a.end(), "-h") != a.end();
}

int print_help(const std::string& cmd) {
  for (const Usage& u : kUsages)
    if (cmd == u.cmd) std::cout << "usage: " << u.text;
  return 0;
}

// A numeric option's value: all of it a number, or the option is refused by name.
double number_arg(const std::string& option, const std::string& v) {
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || errno == ERANGE || !std::isfinite(x))
    throw ConfigError(option + ": expected a number, got '" + v + "'");
  return x;
}

long integer_arg(const std::string& option, const std::string& v) {
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || end != v.c_str() + v.size() || errno == ERANGE)
    throw ConfigError(option + ": expected an integer, got '" + v + "'");
  return x;
}

// The config file, read and checked; every error names the file.
Config load(const std::string& path) {
  const nlohmann::json j = read_json_file(path);  // its errors start with the path
  try {
    return parse_config(j);
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

int usage_error(const std::string& m) {
  std::cerr << "shearcell: " << m << "\n(run 'shearcell --help')\n";
  return kBadInput;
}

int cmd_run(const std::vector<std::string>& a) {
  if (wants_help(a)) return print_help("run");
  std::string config, out;
  RunOptions o;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == "-o" && i + 1 < a.size()) out = a[++i];
    else if (a[i] == "--resume") o.resume = true;
    else if (a[i] == "--resume-or-start") o.resume = o.or_start = true;
    else if (a[i] == "--quiet") o.progress = false;
    else if (a[i] == "--stop-at" && i + 1 < a.size()) o.stop_at = number_arg("--stop-at", a[++i]);
    else if (config.empty() && a[i][0] != '-') config = a[i];
    else return usage_error("run: unexpected argument '" + a[i] + "'");
  }
  if (config.empty()) return usage_error("run: missing CONFIG.json");
  if (out.empty()) return usage_error("run: missing -o OUT.h5");
  o.out_path = out;
  check_output_path(out, {config}, "-o", {".partial", ".ckpt", ".ckpt.data", ".ckpt.tmp"});
  install_interrupt_handlers();  // a signal while the scene is built ends the run with 130 too
  Simulation sim(load(config));
  try {
    return sim.run(o);
  } catch (const UnstableError& e) {
    remove_quietly(out + ".partial");
    remove_checkpoint(out);
    std::cerr << "shearcell: " << e.what() << "\n";
    return kUnstable;
  }
}

int cmd_validate(const std::vector<std::string>& a) {
  if (wants_help(a)) return print_help("validate");
  if (a.size() != 1) return usage_error("validate: expected one CONFIG.json");
  const Config c = load(a[0]);
  nlohmann::json j = c.resolved;
  j["derived"] = c.derived;
  std::cout << j.dump(2) << "\n";
  return kOk;
}

// The key table as the workflow's JSON Schema (YAML or JSON) or docs/config.md's tables.
int cmd_schema(const std::vector<std::string>& a) {
  if (wants_help(a)) return print_help("schema");
  const std::string f = a.empty() ? "--yaml" : a[0];
  if (a.size() > 1) return usage_error("schema: expected at most one of --yaml, --json, --markdown");
  if (f == "--yaml") std::cout << keys_schema_yaml();
  else if (f == "--json") std::cout << keys_schema().dump(2) << "\n";
  else if (f == "--markdown") std::cout << keys_markdown();
  else return usage_error("schema: unexpected argument '" + f + "'");
  return kOk;
}

std::vector<std::string> split_names(const std::string& s) {
  std::vector<std::string> out;
  std::size_t a = 0;
  while (a <= s.size()) {
    const std::size_t b = std::min(s.find(',', a), s.size());
    if (b > a) out.push_back(s.substr(a, b - a));
    a = b + 1;
  }
  return out;
}

// Exit 0 when every file is a complete, undamaged result; else 4, naming each bad file.
int cmd_verify(const std::vector<std::string>& a) {
  if (wants_help(a)) return print_help("verify");
  if (a.empty()) return usage_error("verify: expected FILE.h5...");
  int rc = kOk;
  for (const std::string& f : a) {
    const std::string why = looks_like_checkpoint(f) ? check_checkpoint_digests(f) : check_result(f);
    if (why.empty()) {
      std::cout << f << ": ok\n";
    } else {
      std::cerr << "shearcell: " << f << ": " << why << "\n";
      rc = kDamaged;
    }
  }
  return rc;
}

int cmd_bench(const std::vector<std::string>& a) {
  if (wants_help(a)) return print_help("bench");
  BenchOptions o;
  std::string which = "sheared";
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == "--steps" && i + 1 < a.size()) o.steps = integer_arg("--steps", a[++i]);
    else if (a[i] == "--warm" && i + 1 < a.size()) o.warm = number_arg("--warm", a[++i]);
    else if (a[i] == "--repeat" && i + 1 < a.size()) o.repeat = static_cast<int>(std::clamp(integer_arg("--repeat", a[++i]), -1L, 1000000L));
    else if (a[i] == "--case" && i + 1 < a.size()) which = a[++i];
    else if (a[i] == "--state" && i + 1 < a.size()) o.state_path = a[++i];
    else if (a[i] == "--frame" && i + 1 < a.size()) o.state_frame = integer_arg("--frame", a[++i]);
    else if (a[i] == "--list") {
      for (const BenchCase& c : bench_cases()) std::printf("%-20s %s\n", c.name.c_str(), c.what.c_str());
      return kOk;
    } else if (a[i] == "--config" && i + 1 < a.size()) {
      o.base = read_json_file(a[++i]);
    } else return usage_error("bench: unexpected argument '" + a[i] + "'");
  }
  if (o.steps < 1) return usage_error("bench: --steps must be >= 1");
  if (o.repeat < 1) return usage_error("bench: --repeat must be >= 1");
  std::vector<std::string> names;
  if (which == "all") {
    for (const BenchCase& c : bench_cases()) names.push_back(c.name);
  } else {
    names = split_names(which);
  }
  if (names.empty()) return usage_error("bench: --case needs a name (shearcell bench --list)");
  const std::vector<BenchRow> rows = run_bench_cases(names, o);
  if (rows.size() == 1) {
    const BenchResult& r = rows[0].last;
    const double best = *std::min_element(rows[0].ns.begin(), rows[0].ns.end());
    std::cout << "case " << rows[0].name << "\n"
              << "disks " << r.disks << "\n"
              << "steps " << r.steps << "\n"
              << "contacts_per_disk " << r.contacts_per_disk << "\n"
              << "table_rebuilds " << r.rebuilds << "\n"
              << "ns_per_particle_step " << best << "\n";
    return kOk;
  }
  // One line per case: the minimum over the repeats, the largest, and the ratio of the
  // minimum to the first case's minimum.
  const double ref = *std::min_element(rows[0].ns.begin(), rows[0].ns.end());
  std::printf("%-20s %8s %8s %8s %9s  %s\n", "case", "ns_min", "ns_max", "ratio", "contacts", "what");
  for (const BenchRow& r : rows) {
    const double lo = *std::min_element(r.ns.begin(), r.ns.end()), hi = *std::max_element(r.ns.begin(), r.ns.end());
    std::printf("%-20s %8.2f %8.2f %8.3f %9.2f  %s\n", r.name.c_str(), lo, hi, lo / ref, r.last.contacts_per_disk,
                r.what.c_str());
  }
  // The overhead over the floor, after the table and a blank line (where bench/versus.py stops
  // reading the table).
  for (const BenchRow& r : rows)
    if (r.name == "floor")
      std::printf("\nfloor: neighbour search %.2f ns per particle-step besides (left out of the floor)\n",
                  r.last.search_ns);
  for (const auto& [name, x] : overheads_over_floor(rows))
    std::printf("overhead_over_floor %s %.3f\n", name.c_str(), x);
  return kOk;
}

// KEY=VALUE -> {"a": {"b": VALUE}} for KEY a.b; VALUE is JSON (a bare word is a string).
nlohmann::json set_patch(const std::string& kv) {
  const std::size_t eq = kv.find('=');
  if (eq == std::string::npos || eq == 0) throw ConfigError("--set: expected KEY=VALUE, got '" + kv + "'");
  nlohmann::json value;
  try {
    value = nlohmann::json::parse(kv.substr(eq + 1));
  } catch (const nlohmann::json::parse_error&) {
    value = kv.substr(eq + 1);
  }
  const std::string path = kv.substr(0, eq);
  std::vector<std::string> keys;
  for (std::size_t a = 0; a <= path.size();) {
    const std::size_t b = std::min(path.find('.', a), path.size());
    keys.push_back(path.substr(a, b - a));
    a = b + 1;
  }
  nlohmann::json j = value;
  for (auto it = keys.rbegin(); it != keys.rend(); ++it) j = nlohmann::json{{*it, j}};
  return j;
}

int cmd_export(const std::vector<std::string>& a) {
  if (wants_help(a)) return print_help("export");
  std::string in, data, dump, forces, frame_arg = "-1";
  nlohmann::json patch = nlohmann::json::object();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == "--frame" && i + 1 < a.size()) frame_arg = a[++i];
    else if (a[i] == "--lammps" && i + 1 < a.size()) data = a[++i];
    else if (a[i] == "--dump" && i + 1 < a.size()) dump = a[++i];
    else if (a[i] == "--forces" && i + 1 < a.size()) forces = a[++i];
    else if (a[i] == "--set" && i + 1 < a.size()) patch.merge_patch(set_patch(a[++i]));
    else if (in.empty() && a[i][0] != '-') in = a[i];
    else return usage_error("export: unexpected argument '" + a[i] + "'");
  }
  if (in.empty()) return usage_error("export: missing RUN.h5");
  if (data.empty() && dump.empty() && forces.empty()) return usage_error("export: nothing to write (--lammps, --dump or --forces)");
  const bool all = frame_arg == "all";
  char* end = nullptr;
  const long frame = all ? 0 : std::strtol(frame_arg.c_str(), &end, 10);
  if (!all && (end == frame_arg.c_str() || *end != '\0')) return usage_error("export: --frame takes an integer or 'all'");
  if (all && (!data.empty() || !forces.empty())) return usage_error("export: --frame all is for --dump only");
  // each output written as OUT.partial and renamed when whole; checked before anything is read
  std::vector<std::pair<std::string, std::string>> outs;
  for (const auto& [option, path] : {std::pair<const char*, std::string&>{"--lammps", data}, {"--dump", dump}, {"--forces", forces}}) {
    if (path.empty()) continue;
    std::vector<std::string> others = {in};
    for (const auto& o : outs) others.push_back(o.second);
    check_output_path(path, others, option);
    for (const auto& o : outs)
      if (o.second == path) return usage_error(std::string("export: ") + option + " and " + o.first + " name the same file");
    outs.emplace_back(option, path);
  }
  const auto partial = [](const std::string& p) { return p + ".partial"; };
  struct Cleanup {
    std::vector<std::string> files;
    ~Cleanup() {
      for (const auto& f : files) remove_quietly(f);
    }
  } cleanup;
  for (const auto& o : outs) cleanup.files.push_back(partial(o.second));
  try {
    if (all) {
      const std::size_t n = h5md_frame_count(in);
      for (std::size_t k = 0; k < n; ++k)
        append_lammps_dump(read_h5md_frame(in, static_cast<long>(k)), partial(dump), k == 0);
      rename_durable(partial(dump), dump);
      std::cerr << "shearcell: wrote " << n << " frames to " << dump << "\n";
      return kOk;
    }
    const H5mdFrame f = read_h5md_frame(in, frame);
    if (!data.empty()) write_lammps_data(f, partial(data));
    if (!dump.empty()) append_lammps_dump(f, partial(dump), true);
    if (!forces.empty()) {
      nlohmann::json cfg = nlohmann::json::parse(f.config);
      cfg["fill"].erase("phi");  // the counts are resolved
      cfg.merge_patch(patch);
      Simulation sim(parse_config(cfg));
      const World& w = sim.world();
      if (w.d.n != f.x.size()) throw ConfigError("export --forces: the config builds " + std::to_string(w.d.n) + " disks, the file has " + std::to_string(f.x.size()));
      for (std::size_t i = 0; i < w.d.n; ++i)
        if (w.d.radius[i] != f.radius[i] || w.d.mass[i] != f.mass[i])
          throw ConfigError("export --forces: disk " + std::to_string(i) + " differs from the file's (radius or mass): --set changed the disks");
      transplant(DiskState{f.x, f.y, f.vx, f.vy, f.w, static_cast<long>(f.step)}, sim, true);
      std::FILE* o = std::fopen(partial(forces).c_str(), "w");
      if (!o) throw std::runtime_error("cannot write " + partial(forces));
      std::fprintf(o, "# shearcell forces on %s frame %zu (t = %.17g s): id fx fy tz (N, N m)\n", in.c_str(), f.index, f.time);
      for (std::size_t i = 0; i < w.d.n; ++i)
        std::fprintf(o, "%zu %.17g %.17g %.17g\n", i + 1, w.d.fx[i], w.d.fy[i], w.d.tq[i]);
      if (std::fclose(o) != 0) throw std::runtime_error("cannot write " + partial(forces));
    }
    for (const auto& o : outs) rename_durable(partial(o.second), o.second);
    std::cerr << "shearcell: frame " << f.index << " of " << f.frames << " (step " << f.step << ", t = " << f.time
              << " s): " << f.x.size() << " disks, " << f.inner.bx.size() + f.outer.bx.size() << " bumps\n";
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const ConfigError*>(&e)) throw;
    std::cerr << "shearcell: export: " << e.what() << "\n";
    return kBadInput;
  }
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails the write with EFBIG, reported like a full disk,
  // instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  // A closed progress pipe (stderr) must not stop a run: writes to it fail quietly instead.
  std::signal(SIGPIPE, SIG_IGN);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage_all();
    return args.empty() ? kBadInput : kOk;
  }
  if (args[0] == "--version") {
    std::cout << "shearcell " << git_revision() << " (" << SHEARCELL_BUILD << ")\n";
    return kOk;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  try {
    if (cmd == "run") return cmd_run(args);
    if (cmd == "validate") return cmd_validate(args);
    if (cmd == "verify") return cmd_verify(args);
    if (cmd == "bench") return cmd_bench(args);
    if (cmd == "schema") return cmd_schema(args);
    if (cmd == "export") return cmd_export(args);
    return usage_error("unknown command '" + cmd + "'");
  } catch (const ConfigError& e) {
    std::cerr << "shearcell: invalid input: " << e.what() << "\n";
    return kBadInput;
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "shearcell: invalid input: " << e.what() << "\n";
    return kBadInput;
  } catch (const Interrupted& e) {
    std::cerr << "shearcell: " << e.what() << "\n";
    return kInterrupted;
  } catch (const DamagedFile& e) {
    std::cerr << "shearcell: damaged file: " << e.what() << "\n";
    return kDamaged;
  } catch (const IoError& e) {
    std::cerr << "shearcell: write failed: " << e.what() << "\n";
    return kWriteFailed;
  } catch (const std::bad_alloc&) {
    std::cerr << "shearcell: error: out of memory\n";
    return kInternal;
  } catch (const std::exception& e) {
    std::cerr << "shearcell: error: " << e.what() << "\n";
    return kInternal;
  }
}
