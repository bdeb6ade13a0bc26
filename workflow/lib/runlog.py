"""What a finished workflow run leaves behind, read back: Snakemake's own log (when each job
started and ended), its benchmark files (each job's wall and CPU time) and the kernel's last
log line (steps and ns per particle-step). Read by the numbers rule (workflow/lib/numbers.py)
and by bench/paper_time.py."""
import csv
import datetime as dt
import re
from pathlib import Path

STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]$")
RULE = re.compile(r"^(?:local)?(?:checkpoint )?rule (\S+):$")
JOBID = re.compile(r"^\s+jobid: (\d+)$")
FINISHED = re.compile(r"^Finished job (\d+)\.$")
DONE = re.compile(r"done, (\d+) steps in ([0-9.]+) s \(([0-9.]+) ns per particle-step\)")


def parse_snakemake_log(path):
    """Jobs as {jobid: {"rule", "start", "end"}} (datetimes); and the first and last stamp."""
    jobs, now, rule, first, last = {}, None, None, None, None
    for line in Path(path).read_text(errors="replace").splitlines():
        m = STAMP.match(line)
        if m:
            now = dt.datetime.strptime(m.group(1), "%a %b %d %H:%M:%S %Y")
            first = first or now
            last = now
            continue
        m = RULE.match(line)
        if m:
            rule = m.group(1)
            continue
        m = JOBID.match(line)
        if m and rule:
            jobs[int(m.group(1))] = {"rule": rule, "start": now, "end": None}
            rule = None
            continue
        m = FINISHED.match(line)
        if m and int(m.group(1)) in jobs:
            jobs[int(m.group(1))]["end"] = now
    return jobs, first, last


def newest_log_with(root, rule="simulate"):
    """(path, jobs, first, last) of the newest .snakemake/log/*.snakemake.log that ran `rule`,
    or None: the invocation that did the work, not a later one that only finished it off."""
    logs = sorted((Path(root) / ".snakemake" / "log").glob("*.snakemake.log"),
                  key=lambda q: q.stat().st_mtime, reverse=True)
    for path in logs:
        jobs, first, last = parse_snakemake_log(path)
        if any(j["rule"] == rule for j in jobs.values()):
            return path, jobs, first, last
    return None


def union_seconds(intervals):
    """Seconds covered by the union of (start, end) intervals."""
    total, end = 0.0, None
    for a, b in sorted(intervals):
        if end is None or a > end:
            total += (b - a).total_seconds()
            end = b
        elif b > end:
            total += (b - end).total_seconds()
            end = b
    return total


def read_benchmark(path):
    """{"s", "cpu_time"} of a Snakemake benchmark file (its last row), or None."""
    try:
        with open(path) as fh:
            rows = list(csv.DictReader(fh, delimiter="\t"))
    except OSError:
        return None
    if not rows:
        return None
    r = rows[-1]
    try:
        return {"s": float(r["s"]), "cpu_time": float(r.get("cpu_time") or "nan")}
    except (KeyError, ValueError):
        return None


def read_benchmarks(root, rule="simulate"):
    """{job: {"s", "cpu_time"}} of results/benchmarks/<rule>/**/*.tsv, the job named by its
    file's path below the rule's folder, less .tsv (the run id for `simulate`)."""
    out = {}
    base = Path(root) / "results" / "benchmarks" / rule
    for p in sorted(base.rglob("*.tsv")):
        b = read_benchmark(p)
        if b:
            out[str(p.relative_to(base))[: -len(".tsv")]] = b
    return out


def read_kernel_logs(root):
    """{run id: {"steps", "kernel_s", "ns", "particle_steps"}} from logs/simulate/*.log."""
    out = {}
    for p in sorted((Path(root) / "logs" / "simulate").glob("*.log")):
        hits = DONE.findall(p.read_text(errors="replace"))
        if hits:
            steps, secs, ns = hits[-1]
            out[p.stem] = {"steps": int(steps), "kernel_s": float(secs), "ns": float(ns),
                           "particle_steps": float(secs) * 1e9 / float(ns)}
    return out
