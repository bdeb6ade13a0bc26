#!/usr/bin/python3
"""How the kernel's cost grows with the number of disks (docs/speed.md, "How the cost grows with N").

Cells of N disks in a wider annulus at the same packing fraction (the paper's phi = 0.811,
Table II species in the reference ratio, the reference inner ring, turning at 0.1 s-1),
each prepared by compression in --compress s (default 2), --relax s of relaxation (0.5) and
--warm s of shear (0.5), then timed with `shearcell bench` (thread CPU time, ns per
particle-step):

  one core     each N alone, pinned to --cpu;
  two cores    two runs of the same cell side by side, pinned to cores 0 and 1 (what the
               workflow does with `--cores 2`), against one alone on the same machine;
               and (--two-threads) one run on two threads (numerics.threads = 2, wall time)
               against the same run on one, alternating.

  /usr/bin/python3 bench/scaling.py [--sizes 3000,30000,300000,1000000] [--repeat 3]
                                    [--side-by-side 3000,30000] [--two-threads 3000,30000]
                                    [--json out.json]

Large cells: the preparation of 10^6 disks is ~20 CPU-min, and a fast compression leaves the
packing agitated (its lists rebuilt 50x as often as the reference's), so prepare them once as
runs, resumable, and time their last snapshots; --mu-bottom 0.5 quenches the agitation in the
relaxation (same code path: bottom friction is on at 2e-5 too), and every N gets the same
protocol, so the cells compare:

  /usr/bin/python3 bench/scaling.py --prepare DIR --mu-bottom 0.5 --relax 1   # nice, resumable
  /usr/bin/python3 bench/scaling.py --states DIR [--side-by-side ...]         # on a quiet machine
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
KERNEL = ROOT / "build" / "bin" / "shearcell"
R_IN, R_OUT, N_REF = 0.1032, 0.2524, 2911


def outer_radius(n):
    """R_out of an annulus around the reference inner ring holding n disks at the reference phi."""
    return math.sqrt(R_IN ** 2 + (n / N_REF) * (R_OUT ** 2 - R_IN ** 2))


def cell_config(n, compress=2.0, relax=0.5, mu_bottom=2e-5):
    r_out = outer_radius(n)
    # The lattice fill is looser than the packing (phi 0.66 against 0.80): it starts at
    # R_fill ~ sqrt(R_in^2 + 1.22 (R_out^2 - R_in^2)); compress that gap in `compress` s.
    r_fill = math.sqrt(R_IN ** 2 + 1.23 * (r_out ** 2 - R_IN ** 2))
    return {"fill": {"phi": 0.811},
            "walls": {"outer": {"radius": r_out}},
            "bottom_friction": {"mu": mu_bottom},
            "protocol": {"compression_rate": max(0.01, (r_fill - r_out) / compress), "relax_time": relax,
                         "shear_time": 600.0},
            "output": {"snapshots": {"count": 0}}}


def steps_for(n, particle_steps=2e9):
    return max(2000, min(40000, int(particle_steps / n)))  # at most 40k steps


def prepared_run(n, a, out_dir):
    """cell_<n>.h5: the cell after compression, relaxation and --warm s of shear, one snapshot."""
    out = out_dir / f"cell_{n}.h5"
    if out.exists():
        return out
    cfg = cell_config(n, a.compress, a.relax, a.mu_bottom)
    cfg["protocol"]["shear_time"] = a.warm
    cfg["output"] = {"snapshots": {"start": a.warm, "count": 1}, "checkpoint_interval": 0.25}
    path = out_dir / f"cell_{n}.json"
    path.write_text(json.dumps(cfg))
    log = out_dir / f"cell_{n}.log"
    with open(log, "a") as f:
        r = subprocess.run(["nice", "-n", "19", str(KERNEL), "run", str(path), "-o", str(out), "--resume-or-start"],
                           stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit(f"scaling: preparing {n} disks failed (exit {r.returncode}), see {log}")
    return out


def source_args(src):
    """`bench` arguments of a cell: a config it prepares itself, or a prepared run's last snapshot."""
    return ["--state", str(src), "--frame", "-1"] if str(src).endswith(".h5") else ["--config", str(src)]


def bench(cfg_path, steps, repeat, cpu, warm):
    cmd = ["taskset", "-c", str(cpu), str(KERNEL), "bench", *source_args(cfg_path), "--warm", str(warm),
           "--steps", str(steps), "--repeat", str(repeat)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"scaling: {' '.join(cmd)} failed:\n{r.stderr[-3000:]}")
    rounds = [float(x) for x in re.findall(r"round \d+: [0-9.]+ s cpu, [0-9.]+ s wall, ([0-9.]+) ns", r.stderr)]
    # The work each round did: force-pass entries per disk and table rebuilds (a state still
    # agitated by a fast compression rebuilds far more often than a settled one of any size).
    work = [(float(e), int(b)) for e, b in
            re.findall(r"\(([0-9.]+) in the force pass\), (\d+) rebuilds", r.stderr)]
    prep = re.search(r"prepared in ([0-9.]+) s cpu", r.stderr)
    disks = int(re.search(r"disks (\d+)", r.stdout).group(1))
    contacts = float(re.search(r"contacts_per_disk ([0-9.]+)", r.stdout).group(1))
    return {"disks": disks, "ns": rounds, "ns_min": min(rounds), "contacts_per_disk": contacts,
            "pass_entries_per_disk": [e for e, _ in work], "rebuilds": [b for _, b in work],
            "prep_cpu_s": float(prep.group(1)) if prep else None}


def side_by_side(cfg_path, steps, repeat, warm):
    """Two benches of the same cell at once, on cores 0 and 1."""
    procs = [subprocess.Popen(["taskset", "-c", str(c), str(KERNEL), "bench", *source_args(cfg_path), "--warm",
                               str(warm), "--steps", str(steps), "--repeat", str(repeat)],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for c in (0, 1)]
    out = []
    for p in procs:
        so, se = p.communicate()
        if p.returncode != 0:
            sys.exit("scaling: side-by-side bench failed:\n" + se[-3000:])
        out.append(min(float(x) for x in re.findall(r"round \d+: [0-9.]+ s cpu, [0-9.]+ s wall, ([0-9.]+) ns", se)))
    return out


def two_threads(cfg_path, steps, repeat, warm):
    """The cell on one core and on two threads in one run, alternating, on cores 0 and 1: ns per
    particle-step of each (thread CPU time on one thread; wall time on two, the time a run takes)."""
    cmd = ["taskset", "-c", "0,1", str(KERNEL), "bench", *source_args(cfg_path), "--case", "sheared,two-threads",
           "--warm", str(warm), "--steps", str(steps), "--repeat", str(repeat)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"scaling: {' '.join(cmd)} failed:\n{r.stderr[-3000:]}")
    rounds = {}
    for case, ns in re.findall(r"bench: (\S+)\s+round \d+: [0-9.]+ s cpu, [0-9.]+ s wall, ([0-9.]+) ns", r.stderr):
        rounds.setdefault(case, []).append(float(ns))
    return {"one_thread_ns": rounds["sheared"], "two_threads_ns": rounds["two-threads"]}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sizes", default="3000,30000,300000,1000000")
    p.add_argument("--side-by-side", default="3000,30000", help="sizes also run two at a time (cores 0 and 1)")
    p.add_argument("--two-threads", default="", help="sizes also run on two threads in one run (numerics.threads)")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--cpu", type=int, default=1)
    p.add_argument("--compress", type=float, default=2.0, help="seconds of compression")
    p.add_argument("--relax", type=float, default=0.5, help="seconds of relaxation")
    p.add_argument("--warm", type=float, default=0.5, help="seconds of shear before timing")
    p.add_argument("--particle-steps", type=float, default=2e9, help="timed per round (at least 2000 steps)")
    p.add_argument("--mu-bottom", type=float, default=2e-5, help="bottom friction of the cells (0.5 quenches)")
    p.add_argument("--prepare", help="only prepare each cell as DIR/cell_N.h5 (resumable), at nice 19")
    p.add_argument("--states", help="time the prepared cells DIR/cell_N.h5 instead of preparing in the bench")
    p.add_argument("--json")
    a = p.parse_args()
    cpu_model = next((l.split(":", 1)[1].strip() for l in subprocess.run(["lscpu"], capture_output=True, text=True)
                      .stdout.splitlines() if l.startswith("Model name")), "?")
    print(f"CPU: {cpu_model}; load {os.getloadavg()[0]:.2f}", flush=True)
    work = Path(tempfile.mkdtemp(prefix="scaling_"))
    results = {"cpu": cpu_model, "sizes": [], "states": a.states, "mu_bottom": a.mu_bottom,
               "protocol": {"compress": a.compress, "relax": a.relax, "warm": a.warm}}
    pairs = {int(x) for x in a.side_by_side.split(",") if x}
    threaded = {int(x) for x in a.two_threads.split(",") if x}
    sizes = [int(x) for x in a.sizes.split(",")]
    if a.prepare:
        Path(a.prepare).mkdir(parents=True, exist_ok=True)
        for n in sizes:
            print(f"prepared {prepared_run(n, a, Path(a.prepare))}", flush=True)
        return
    for n in sizes:
        if a.states:
            cfg = Path(a.states) / f"cell_{n}.h5"
            if not cfg.exists():
                sys.exit(f"scaling: {cfg} is missing: run --prepare {a.states} first")
        else:
            cfg = work / f"cell_{n}.json"
            cfg.write_text(json.dumps(cell_config(n, a.compress, a.relax, a.mu_bottom)))
        steps = steps_for(n, a.particle_steps)
        r = bench(cfg, steps, a.repeat, a.cpu, a.warm)
        r.update({"requested": n, "outer_radius": outer_radius(n), "steps": steps, "load": os.getloadavg()[0]})
        line = (f"N = {r['disks']:8d} (R_out {r['outer_radius']:.3f} m, {r['contacts_per_disk']:.2f} contacts per disk): "
                f"{r['ns_min']:.2f} ns per particle-step (min of {a.repeat} x {steps} steps; all {r['ns']}; "
                f"force-pass entries per disk {r['pass_entries_per_disk']}, rebuilds {r['rebuilds']})")
        if n in pairs:
            both = side_by_side(cfg, steps, a.repeat, a.warm)
            r["side_by_side_ns"] = both
            line += f"; two side by side: {both[0]:.2f} and {both[1]:.2f} ns"
        if n in threaded:
            t = two_threads(cfg, steps, a.repeat, a.warm)
            r.update(t)
            one, two = min(t["one_thread_ns"]), min(t["two_threads_ns"])
            line += f"; two threads in one run: {two:.2f} ns wall against {one:.2f} on one ({one / two:.2f}x)"
            if n in pairs:
                both = r["side_by_side_ns"]
                line += (f"; two cores' throughput against one core: side by side "
                         f"{r['ns_min'] * (1 / both[0] + 1 / both[1]):.2f}x, threads {one / two:.2f}x")
        results["sizes"].append(r)
        print(line + f"; load {r['load']:.2f}", flush=True)
    if a.json:
        Path(a.json).write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
