"""What one results tree measured, as one machine-readable file: results/numbers.json.

Written by the `numbers` rule (workflow/rules/numbers.smk) at the end of `all`, from files the
run itself made: the checks (results/checks.json), the seed-stability table
(results/stability.json), Snakemake's benchmark files (wall and CPU time of every job), the
kernel's last log line of every simulation (its particle-steps), the Snakemake log of the
invocation that ran the simulations (the main job's wall time), the figures' captions, and,
where they exist in the tree, the LAMMPS race (results/race.json, bench/lammps_race.py --json)
and the speed/accuracy sweep (results/tradeoff/tradeoff.json). The book's generated pages
(docs/results.md and the marked numbers of README.md and docs/) are made from a committed
copy of this file, docs/data/numbers.json (workflow/lib/book.py).
"""
import datetime as _dt
import json
import platform
import subprocess
from pathlib import Path

from workflow.lib import runlog

SCHEMA = "shearcell-numbers/1"
VERDICTS = ("PASS", "FAIL", "INCONCLUSIVE", "NOT COMPUTABLE")
CLAIM_STATUSES = ("reproduced", "not reproduced", "undecided", "not computable")


def cpu_model():
    """lscpu's "Model name" (the CPU every time in this file was measured on)."""
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                return line.split(":", 1)[1].strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    return platform.processor() or "unknown"


def _detail(r):
    detail = r.get("reason") or ""
    if r.get("note"):
        detail = f"{detail} — note: {r['note']}" if detail else f"note: {r['note']}"
    return detail


def _seeds(r):
    from paper_checks.report import seeds_cell
    return "—" if r.get("verdict") == "NOT COMPUTABLE" else seeds_cell(r)


def _robustness(r):
    """The row's robustness (the checks table's column and whether the verdict is robust), when
    the checker judged the alternatives."""
    from paper_checks.robustness import cell
    return {"robustness": cell(r), "robust": r["robust"]} if "robust" in r else {}


def checks_numbers(doc):
    """The verdicts and claims of results/checks.json, and one row per check for the table."""
    summary = doc["summary"]
    claims = doc.get("claim_summary", [])
    by_status = {s: sum(1 for c in claims if c["status"] == s) for s in CLAIM_STATUSES}
    return {
        "verdicts": {v: summary.get(v, 0) for v in VERDICTS},
        "total": summary["total"],
        "claims": {**by_status, "total": len(claims),
                   **({"robust": sum(1 for c in claims if c["robust"])}
                      if claims and all(c.get("robust") is not None for c in claims) else {})},
        "claim_rows": claims,
        "rows": [{"id": r["id"], "claim": r["claim"], "figure": r.get("figure"), "paper": r.get("paper"),
                  "ours": r.get("ours"), "expected": r.get("expected"), "verdict": r["verdict"],
                  "seeds": _seeds(r), "detail": _detail(r), **_robustness(r)} for r in doc["claims"]],
    }


def main_job_numbers(root, cores):
    """Wall time of the invocation that ran the simulations; CPU time of every benchmarked job;
    the kernel's share of that CPU time and its CPU time per particle-step."""
    root = Path(root)
    cpu = {}
    for rule_dir in sorted((root / "results" / "benchmarks").glob("*")):
        cpu[rule_dir.name] = sum(b["cpu_time"] for b in runlog.read_benchmarks(root, rule_dir.name).values())
    sims = runlog.read_benchmarks(root, "simulate")
    kernel = runlog.read_kernel_logs(root)
    psteps = sum(k["particle_steps"] for k in kernel.values())
    out = {"simulations": len(sims), "cores": cores, "cpu_s": sum(cpu.values()), "cpu_s_by_rule": cpu,
           "kernel_cpu_s": cpu.get("simulate", 0.0), "kernel_wall_s": sum(b["s"] for b in sims.values()),
           "particle_steps": psteps}
    out["cpu_h"] = out["cpu_s"] / 3600
    out["kernel_share"] = out["kernel_cpu_s"] / out["cpu_s"] if out["cpu_s"] else None
    out["ns_per_particle_step_cpu"] = out["kernel_cpu_s"] * 1e9 / psteps if psteps else None
    found = runlog.newest_log_with(root, "simulate")
    if found:
        path, jobs, first, last = found
        out["wall_s"] = (last - first).total_seconds()
        out["wall_h"] = out["wall_s"] / 3600
        out["snakemake_log"] = path.name
    return out


def race_numbers(doc):
    """The LAMMPS race: both sides' ns per disk-step and their ratio, variant by variant."""
    out = {"cpu": doc.get("cpu"), "disks": doc.get("disks"), "steps": doc.get("steps"),
           "repeat": doc.get("repeat"), "shearcell_ns_min": doc.get("shearcell_ns_min"), "variants": {}}
    for name, v in doc.get("variants", {}).items():
        ratios = v.get("ratios") or []
        out["variants"][name.replace("/", "_").replace("+", "_")] = {
            "name": name, "ns_min": v.get("ns_min"), "ratio_of_minima": v.get("ratio_of_minima"),
            "ratio_median": v.get("ratio_median"), "ratio_low": min(ratios) if ratios else None,
            "ratio_high": max(ratios) if ratios else None, "same_forces": v.get("same_forces")}
    return out


def tradeoff_numbers(doc, md_text):
    """The sweep's answer and its table (tradeoff.md as the workflow writes it)."""
    cells = {c["id"]: {"cost": c.get("cost"), "ns_per_particle_step": c.get("ns_per_particle_step"),
                       "vt_log": (c.get("norms") or {}).get("vt_log"), "inside_noise": c.get("inside_noise"),
                       "status": c.get("status")}
             for c in doc.get("cell", [])}
    floor = {k: {q: v[q] for q in ("mean", "min", "max")} for k, v in doc["noise_floor"]["norms"].items()}
    body = md_text.split("\n", 1)[1].lstrip("\n") if md_text.startswith("# ") else md_text
    return {"name": doc.get("name"), "cpu": doc.get("cpu_model"), "cheapest_inside_noise": doc.get("cheapest_inside_noise"),
            "least_ratio_inside_noise": doc.get("least_ratio_inside_noise"), "noise_floor": floor,
            "noise_floor_seeds": doc["noise_floor"].get("seeds"), "cells": cells, "table_md": body}


def stability_numbers(doc, md_text):
    """The seed-stability table (paper_checks.stability --json/--md) of the run's checks, and
    its totals per seed factor: verdicts and claims two independent runs would judge apart."""
    from paper_checks.stability import expected_claim_differences, expected_differences
    records, meta = doc["checks"], doc["meta"]
    totals = {}
    for f in meta["factors"]:
        e, pall = expected_differences(records, f)
        ce, cp = expected_claim_differences(records, f)
        totals["x" + f"{f:g}".replace(".", "_")] = {"factor": f, "verdicts_differ": e, "p_all_same": pall,
                             "claims_differ": ce, "p_claims_same": cp}
    body = md_text.split("\n", 1)[1].lstrip("\n") if md_text.startswith("# ") else md_text
    return {"draws": meta["draws"], "n_sigma": meta["n_sigma"], "factors": meta["factors"],
            "totals": totals, "table_md": body}


def _read_json(path):
    p = Path(path)
    return json.loads(p.read_text()) if p.is_file() else None


def collect(root, *, config_files, profile, cores, revision, figures, date=None):
    """The whole numbers.json document of the results tree under `root` (a checkout)."""
    root = Path(root)
    doc = {"schema": SCHEMA,
           "source": {"what": "results/numbers.json of one workflow run", "profile": profile,
                      "config": list(config_files), "revision": revision, "cpu": cpu_model(),
                      "date": (date or _dt.datetime.now(_dt.timezone.utc)).strftime("%Y-%m-%d %H:%M UTC"),
                      "cores": cores},
           "checks": checks_numbers(json.loads((root / "results" / "checks.json").read_text())),
           "main_job": main_job_numbers(root, cores),
           "figures": figures}
    stab = _read_json(root / "results" / "stability.json")
    if stab is not None:
        doc["stability"] = stability_numbers(stab, (root / "results" / "stability.md").read_text())
    race = _read_json(root / "results" / "race.json")
    if race is not None:
        doc["race"] = race_numbers(race)
    trade = _read_json(root / "results" / "tradeoff" / "tradeoff.json")
    if trade is not None:
        doc["tradeoff"] = tradeoff_numbers(trade, (root / "results" / "tradeoff" / "tradeoff.md").read_text())
    return doc


OPTIONAL = ("results/race.json", "results/tradeoff/tradeoff.json", "results/tradeoff/tradeoff.md")


def optional_inputs(root="."):
    """The measurements that only some trees hold (the race, the sweep): inputs of the numbers
    rule when present, so that adding one remakes numbers.json."""
    return [p for p in OPTIONAL if (Path(root) / p).is_file()]
