#!/usr/bin/python3
"""Two kernel binaries on the same bench cases, side by side: is a change no slower?

Runs `shearcell bench` of binary A and binary B in alternation (A B A B ...), each pinned
to --cpu (a taskset CPU list: 0,1 for the two-threads case), each preparing the same
reference cell, and prints per case the minimum ns per
particle-step of each and their ratio B/A (thread CPU time; the minimum over rounds, the
figure least disturbed by a shared machine). Build the other revision in a worktree first:

  git worktree add /tmp/base main && cmake -S /tmp/base -B /tmp/base/build -DCMAKE_BUILD_TYPE=Release \\
      && cmake --build /tmp/base/build -j2 --target shearcell
  /usr/bin/python3 bench/versus.py /tmp/base/build/bin/shearcell build/bin/shearcell \\
      [--case sheared,tangential-spring] [--rounds 3] [--repeat 2] [--cpu 1] [--json out.json]

A case the two binaries name differently is given as A_NAME=B_NAME (springs=tangential-spring)
and reported under B's name.
"""
import argparse
import json
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from workflow.lib.numbers import cpu_model  # noqa: E402  (the project's one CPU-model reader)


def table(stdout):
    """{case: ns_min} from what `shearcell bench` prints on stdout: a table for several cases
    (up to a blank line), key-value lines ("case NAME", "ns_per_particle_step X") for one."""
    rows = {}
    lines = stdout.splitlines()
    start = next((i for i, l in enumerate(lines) if l.split()[:2] == ["case", "ns_min"]), None)
    if start is not None:
        for line in lines[start + 1:]:
            f = line.split()
            if not f:  # the table ends at its first blank line (the floor's overheads follow)
                break
            rows[f[0]] = float(f[1])
        return rows
    kv = dict(l.split(None, 1) for l in lines if len(l.split()) == 2)
    if "case" in kv and "ns_per_particle_step" in kv:
        return {kv["case"]: float(kv["ns_per_particle_step"])}
    raise ValueError("no bench result in the output")


def run_once(binary, cases, repeat, cpu):
    cmd = ["taskset", "-c", str(cpu), binary, "bench", "--case", cases, "--repeat", str(repeat)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"versus: {' '.join(cmd)} failed:\n{r.stderr[-3000:]}")
    return table(r.stdout)


def case_names(spec):
    """(A's names, B's names) of a --case list whose entries are NAME or A_NAME=B_NAME."""
    pairs = [c.split("=", 1) if "=" in c else [c, c] for c in spec.split(",") if c]
    return [a for a, _ in pairs], [b for _, b in pairs]


def compare(rounds_a, rounds_b, names_a=None, names_b=None):
    """Per case (B's name): the minimum of each binary over its rounds and the ratio B/A."""
    names_a = names_a or list(rounds_a[0])
    names_b = names_b or names_a
    out = {}
    for ca, cb in zip(names_a, names_b):
        a = min(r[ca] for r in rounds_a)
        b = min(r[cb] for r in rounds_b)
        out[cb] = {"a_ns": a, "b_ns": b, "ratio": b / a}
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("a", help="the baseline binary")
    ap.add_argument("b", help="the binary under test")
    ap.add_argument("--case", default="sheared,tangential-spring")
    ap.add_argument("--rounds", type=int, default=3, help="alternations of A and B")
    ap.add_argument("--repeat", type=int, default=2, help="rounds within one bench call")
    ap.add_argument("--cpu", default="1", help="taskset's CPU list: one CPU, or 0,1 for the two-threads case")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    names_a, names_b = case_names(args.case)
    ra, rb = [], []
    for _ in range(args.rounds):
        ra.append(run_once(args.a, ",".join(names_a), args.repeat, args.cpu))
        rb.append(run_once(args.b, ",".join(names_b), args.repeat, args.cpu))
    result = compare(ra, rb, names_a, names_b)
    with open("/proc/loadavg") as f:
        load = f.read().split()[0]
    print(f"# {cpu_model()}, pinned to cpu {args.cpu}, {args.rounds} x (A, B), load {load} at the end")
    print(f"{'case':22s} {'A ns':>8s} {'B ns':>8s} {'B/A':>6s}")
    for case, r in result.items():
        print(f"{case:22s} {r['a_ns']:8.2f} {r['b_ns']:8.2f} {r['ratio']:6.3f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"cpu": cpu_model(), "load_end": float(load), "cases": result}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
