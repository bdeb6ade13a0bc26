#!/usr/bin/python3
"""Where the whole paper's time goes (docs/speed.md, "The whole paper").

Reads what a full run (`snakemake --cores N figures`) leaves behind:
  .snakemake/log/<newest>.snakemake.log   when each job started and finished (the DAG's wall time)
  results/benchmarks/simulate/*.tsv       Snakemake's benchmark of each kernel run (s, cpu_time)
  logs/simulate/*.log                      the kernel's last line: "done, N steps in X s (Y ns per particle-step)"
and prints the paper's wall time, the kernel's share of it, what takes the rest, the kernel's
particle-steps and production speed, and the same particle-steps at LAMMPS's speed measured
on the same machine (bench/lammps_race.py --json, or --lammps-ns).

  /usr/bin/python3 bench/paper_time.py [--root .] [--snakemake-log FILE] [--cores 2]
                                       [--race race.json | --lammps-ns NS] [--json out.json]
"""
import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from workflow.lib.runlog import (parse_snakemake_log, read_benchmarks, read_kernel_logs,  # noqa: E402
                                 union_seconds)


def lammps_ns(args):
    if args.lammps_ns:
        return args.lammps_ns, "--lammps-ns"
    if args.race:
        r = json.loads(Path(args.race).read_text())
        v = r["variants"]["granular"]
        return v["ns_min"], f"{args.race} (LAMMPS pair_style granular, {r['cpu']}, min of {r['repeat']})"
    return None, None


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--root", default=".", help="the checkout the run was made in")
    p.add_argument("--snakemake-log", help="default: the newest .snakemake/log/*.snakemake.log with jobs in it")
    p.add_argument("--cores", type=int, default=2, help="the --cores of the run")
    p.add_argument("--race", help="bench/lammps_race.py --json output measured on the same machine")
    p.add_argument("--lammps-ns", type=float, help="LAMMPS ns per disk-step, if no --race file")
    p.add_argument("--json")
    a = p.parse_args()
    root = Path(a.root)
    logs = [Path(a.snakemake_log)] if a.snakemake_log else sorted((root / ".snakemake" / "log").glob("*.snakemake.log"),
                                                                    key=lambda q: q.stat().st_mtime, reverse=True)
    jobs = first = last = None
    for lg in logs:
        jobs, first, last = parse_snakemake_log(lg)
        if any(j["rule"] == "simulate" for j in jobs.values()):
            break
    if not jobs:
        sys.exit("paper_time: no Snakemake log with jobs (give --snakemake-log)")
    done = {k: j for k, j in jobs.items() if j["end"] is not None}
    wall = (last - first).total_seconds()
    per_rule = defaultdict(lambda: {"jobs": 0, "seconds": 0.0, "longest": 0.0})
    for j in done.values():
        d = (j["end"] - j["start"]).total_seconds()
        r = per_rule[j["rule"]]
        r["jobs"] += 1
        r["seconds"] += d
        r["longest"] = max(r["longest"], d)
    sim = [j for j in done.values() if j["rule"] == "simulate"]
    sim_union = union_seconds([(j["start"], j["end"]) for j in sim])
    last_sim_end = max((j["end"] for j in sim), default=first)
    first_sim_start = min((j["start"] for j in sim), default=first)
    bench = read_benchmarks(root)
    kern = read_kernel_logs(root)
    kernel_s = sum(b["s"] for b in bench.values())
    kernel_cpu_s = sum(b["cpu_time"] for b in bench.values())
    kernel_loop_s = sum(k["kernel_s"] for k in kern.values())
    psteps = sum(k["particle_steps"] for k in kern.values())
    lns, lsrc = lammps_ns(a)
    res = {"snakemake_log": str(lg), "cores": a.cores, "wall_s": wall, "jobs": len(done),
           "per_rule": dict(per_rule), "simulations": len(sim), "kernel_job_s": kernel_s,
           "kernel_loop_s": kernel_loop_s, "kernel_share_of_core_time": kernel_s / (wall * a.cores) if wall else None,
           "wall_with_a_simulation_running_s": sim_union, "before_first_simulation_s": (first_sim_start - first).total_seconds(),
           "after_last_simulation_s": (last - last_sim_end).total_seconds(), "particle_steps": psteps,
           "production_ns_per_particle_step": kernel_loop_s * 1e9 / psteps if psteps else None,
           "kernel_cpu_s": kernel_cpu_s,
           "production_ns_per_particle_step_cpu": kernel_cpu_s * 1e9 / psteps if psteps else None}
    print(f"Snakemake log: {lg}")
    print(f"wall time of the run: {wall:.0f} s ({wall / 60:.1f} min) on {a.cores} cores, {len(done)} jobs")
    print(f"kernel: {len(sim)} simulations, {kernel_s:.0f} s of job time ({kernel_loop_s:.0f} s in the time loops), "
          f"{res['kernel_share_of_core_time']:.0%} of the run's {wall * a.cores:.0f} core-seconds; a simulation "
          f"was running during {sim_union:.0f} s ({sim_union / wall:.0%}) of the wall time")
    print(f"  {psteps:.3g} particle-steps: {res['production_ns_per_particle_step']:.2f} ns each in wall time of the "
          f"time loops ({a.cores} runs side by side, output included), {res['production_ns_per_particle_step_cpu']:.2f} ns "
          f"in CPU time ({kernel_cpu_s:.0f} s, Snakemake's cpu_time of the jobs)")
    print(f"before the first simulation: {res['before_first_simulation_s']:.0f} s; after the last one: "
          f"{res['after_last_simulation_s']:.0f} s")
    print("job time by rule (s):")
    for rule, r in sorted(per_rule.items(), key=lambda kv: -kv[1]["seconds"]):
        print(f"  {rule:24s} {r['jobs']:4d} jobs {r['seconds']:9.1f} s (longest {r['longest']:.1f} s)")
    rest = sorted(((r, v["seconds"]) for r, v in per_rule.items() if r != "simulate"), key=lambda kv: -kv[1])
    if rest:
        res["dominant_rest"] = rest[0][0]
        print(f"the rest is dominated by '{rest[0][0]}' ({rest[0][1]:.0f} s of job time)")
    if lns:
        # CPU against CPU: LAMMPS's loop CPU time per disk-step from the race, the kernel's
        # jobs' CPU time; the wall time the simulations would take grows by that ratio.
        lammps_s = psteps * lns * 1e-9
        ratio = lammps_s / kernel_cpu_s
        sim_wall = sum((j["end"] - j["start"]).total_seconds() for j in sim)
        res.update({"lammps_ns_per_disk_step": lns, "lammps_source": lsrc, "lammps_cpu_s": lammps_s,
                    "lammps_over_kernel": ratio,
                    "paper_wall_at_lammps_speed_s": wall + (ratio - 1) * sim_wall / a.cores})
        print(f"LAMMPS at {lns:.2f} ns per disk-step ({lsrc}): the same particle-steps take {lammps_s:.0f} s of CPU, "
              f"{ratio:.1f}x the kernel's {kernel_cpu_s:.0f} s; with the simulations {ratio:.1f}x longer the run would take "
              f"about {res['paper_wall_at_lammps_speed_s'] / 60:.0f} min on {a.cores} cores instead of {wall / 60:.1f}")
    if a.json:
        Path(a.json).write_text(json.dumps(res, indent=1, default=str))


if __name__ == "__main__":
    main()
