"""What a setting of the main job costs, against how firmly it decides the claims.

For each full run given (`--setting NAME=DIR`, DIR its results/ tree: checks.json, numbers.json
and the studies), at seed counts f times its own (--factors):
- its cost: the run's CPU time (every benchmarked job, simulations and reductions) times f,
  and the wall time on two free cores that CPU time means (CPU / 2: the DAG keeps both cores
  busy but for its tail); measured CPU, so two settings run side by side still compare;
- the claims two independent runs of that setting are expected to judge differently, and the
  chance that they judge all alike (paper_checks.stability: the run's own values and errors
  stand in for the truth);
and, for every pair of settings at f = 1, the claims their two runs judge differently
(paper_checks.compare) beside the number expected if the settings measured the same thing
(one minus the chance that the two runs' draws agree, summed over the claims).

  python3 -m paper_checks.cost --setting paper=L/results --setting fast=F/results [--factors 1,2,4,8]
                               [--draws 400] --json cost.json [--md cost.md] [--png cost.png]
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import claims, compare, stability
from .results import Results
from .values import FAIL, INCONCLUSIVE, PASS

CLAIM_STATES = (PASS, INCONCLUSIVE, FAIL)


def setting_row(name, root, factors, draws, doc):
    """One setting's cost and stability at each factor, from its results tree `root`."""
    root = Path(root)
    numbers = json.loads((root / "numbers.json").read_text())
    job = numbers["main_job"]
    records = stability.analyse(doc, Results(str(root)), factors, draws)
    by_factor = {}
    for f in factors:
        differ, all_same = stability.expected_claim_differences(records, f)
        verdicts, _ = stability.expected_differences(records, f)
        cpu_h = job["cpu_s"] * f / 3600
        by_factor[str(f)] = {"cpu_h": cpu_h, "wall_h_two_cores": cpu_h / 2, "claims_expected_to_differ": differ,
                             "claims_all_same_probability": all_same, "verdicts_expected_to_differ": verdicts}
    source = numbers.get("source", {})
    return {"name": name, "root": str(root), "profile": source.get("profile"), "config": source.get("config"),
            "revision": source.get("revision"), "cpu": source.get("cpu"), "simulations": job["simulations"],
            "cpu_h": job["cpu_s"] / 3600, "kernel_share": job.get("kernel_share"),
            "claims": stability.claim_probabilities(records, 1.0) if 1.0 in factors else {},
            "by_factor": by_factor}


def expected_pair_difference(pa, pb):
    """Claims two runs judge differently when each draws its claims' states from its own
    probabilities (pa, pb: claim -> {state: p}), summed over the claims both have."""
    return float(sum(1.0 - sum(pa[c][s] * pb[c][s] for s in CLAIM_STATES) for c in pa if c in pb))


def pair_row(a, b):
    _, differ, _, contradict, claims_differ = compare.compare(Path(a["root"]) / "checks.json",
                                                               Path(b["root"]) / "checks.json",
                                                               names=(a["name"], b["name"]), in_both=True)
    return {"a": a["name"], "b": b["name"], "claims_differ": claims_differ, "verdicts_differ": differ,
            "contradict": contradict,
            "claims_expected_to_differ": expected_pair_difference(a["claims"], b["claims"])}


def cheapest_firm(row, p=0.9):
    """The smallest factor at which two runs of the setting judge every claim alike with
    probability >= p, and its wall time on two cores (None: no factor given reaches it)."""
    for f, v in sorted(row["by_factor"].items(), key=lambda kv: float(kv[0])):
        if v["claims_all_same_probability"] >= p:
            return {"factor": float(f), "wall_h_two_cores": v["wall_h_two_cores"]}
    return None


def markdown(doc) -> str:
    lines = ["| setting | seeds (× the run's) | CPU h | wall h on 2 cores | claims expected to differ between two runs | "
             "all claims alike |", "|---|---|---|---|---|---|"]
    for row in doc["settings"]:
        for f, v in row["by_factor"].items():
            lines.append(f"| {row['name']} | ×{float(f):g} | {v['cpu_h']:.2f} | {v['wall_h_two_cores']:.2f} | "
                         f"{v['claims_expected_to_differ']:.2f} | {v['claims_all_same_probability']:.2f} |")
    lines.append("")
    for pr in doc["pairs"]:
        lines.append(f"- **{pr['a']} against {pr['b']}** (the runs as measured): {len(pr['claims_differ'])} claims judged "
                     f"differently ({', '.join(map(str, pr['claims_differ'])) or 'none'}), "
                     f"{pr['claims_expected_to_differ']:.2f} expected from the two runs' own scatter; "
                     f"{len(pr['contradict'])} checks PASS in one and FAIL in the other.")
    return "\n".join(lines) + "\n"


def figure(doc, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 3.6), layout="constrained")
    for row in doc["settings"]:
        xs = [v["wall_h_two_cores"] for v in row["by_factor"].values()]
        ys = [v["claims_expected_to_differ"] for v in row["by_factor"].values()]
        ax.plot(xs, ys, "o-", label=row["name"])
        for (f, v), x, y in zip(row["by_factor"].items(), xs, ys):
            ax.annotate(f"×{float(f):g}", (x, y), textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set_xscale("log")
    ax.set_xlabel("wall time on two cores (h)")
    ax.set_ylabel("claims expected to differ\nbetween two runs")
    ax.legend(frameon=False)
    fig.savefig(path, dpi=110)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="paper_checks.cost", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--setting", action="append", required=True, help="NAME=DIR, DIR a run's results/ tree")
    p.add_argument("--factors", default="1,2,4,8")
    p.add_argument("--draws", type=int, default=400)
    p.add_argument("--claims", default=str(claims.DEFAULT_CLAIMS))
    p.add_argument("--json", required=True)
    p.add_argument("--md")
    p.add_argument("--png")
    a = p.parse_args(argv)
    factors = [float(x) for x in a.factors.split(",") if x]
    if not factors or min(factors) <= 0:
        p.error("--factors must be positive numbers")
    doc = claims.load(a.claims)
    settings = []
    for spec in a.setting:
        if "=" not in spec:
            p.error(f"--setting {spec!r}: give NAME=DIR")
        name, root = spec.split("=", 1)
        settings.append(setting_row(name, root, sorted(set(factors) | {1.0}), a.draws, doc))
    pairs = [pair_row(x, y) for i, x in enumerate(settings) for y in settings[i + 1:]]
    out = {"settings": settings, "pairs": pairs, "draws": a.draws,
           "cheapest_firm": {r["name"]: cheapest_firm(r) for r in settings}}
    Path(a.json).write_text(json.dumps(out, indent=1) + "\n")
    text = markdown(out)
    if a.md:
        Path(a.md).write_text(text)
    else:
        sys.stdout.write(text)
    if a.png:
        figure(out, a.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
