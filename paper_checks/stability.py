"""How many verdicts would two independent full runs disagree on, at a given seed count?
(docs/statistics.md, "How many seeds").

For each check, the measurement of the results given (its numbers and their standard errors
from the seeds, as the checker computes them) stands in for the truth. A run with f times as
many seeds per study point measures each number scattered about it by its error/√f, and
reports that error. Drawing such runs (a fixed random seed) and judging each with the check's
own relation gives the probabilities p of PASS, INCONCLUSIVE and FAIL at f, and from them the
chance that two independent runs at f give different verdicts, 1 − Σ p². Summed over the
checks, that is the expected number of verdicts that differ between two full runs: the number
`paper_checks.compare` counts; combined per claim (reproduced when every check PASSES, not
when one FAILS), the expected number of claims judged differently.

What it assumes: the numbers of one measurement scatter independently (the points of a profile
are correlated in truth, and seeds are shared between the points of one study); an error
that is a grid's resolution is not a seed error and is left as it is; errors fall as 1/√seeds.
A check whose central value sits on its bound disagrees between two runs with probability
1 − (0.954² + 2 · 0.023²) ≈ 0.089 at n_sigma = 2 for any seed count: more seeds cannot take
that away.

  python3 -m paper_checks.stability --results P/results [--factors 0.5,1,2,4] [--draws 400]
                                    [--n-sigma K] [--md stability.md] [--json stability.json]
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from collections import Counter

import numpy as np

from . import checker, claims
from .values import FAIL, INCONCLUSIVE, PASS, NotComputable, Profile, ProfilePair, Scalar, Series
from .results import Results

VERDICTS3 = (PASS, INCONCLUSIVE, FAIL)


def _scatter(y, err, s, rng):
    """y and err as a run with 1/s² times the seeds would report them."""
    y = np.asarray(y, float)
    e = np.nan_to_num(np.abs(np.asarray(err, float)), nan=0.0, posinf=0.0) * s
    return y + rng.standard_normal(y.shape) * e, e


def scattered(m, f, rng):
    """One draw of measurement m as a run with f times its seeds would give it."""
    s = 1.0 / math.sqrt(f)
    if isinstance(m, Scalar):
        if m.resolution or not m.err or not math.isfinite(m.err):
            return m
        v, e = _scatter([m.value], [m.err], s, rng)
        return dataclasses.replace(m, value=float(v[0]), err=float(e[0]))
    if isinstance(m, Series):
        v, e = _scatter(m.values, m.errs, s, rng)
        return dataclasses.replace(m, values=list(v), errs=list(e))
    if isinstance(m, Profile):
        if m.err is None:
            return m
        y, e = _scatter(m.y, m.err, s, rng)
        return dataclasses.replace(m, y=y, err=e)
    if isinstance(m, ProfilePair):
        out = m
        if m.err1 is not None:
            y1, e1 = _scatter(m.y1, m.err1, s, rng)
            out = dataclasses.replace(out, y1=y1, err1=e1)
        if m.err2 is not None:
            y2, e2 = _scatter(m.y2, m.err2, s, rng)
            out = dataclasses.replace(out, y2=y2, err2=e2)
        return out
    raise TypeError(type(m).__name__)


def verdict_probabilities(mm, f, draws, rng) -> dict:
    """P(PASS), P(INCONCLUSIVE), P(FAIL) of one run with f times the seeds of measurement mm."""
    c = Counter()
    for _ in range(draws):
        try:
            c[mm.judge(scattered(mm.measured, f, rng)).verdict] += 1
        except (NotComputable, *checker.DEGENERATE):
            c["NOT COMPUTABLE"] += 1
    return {v: c[v] / draws for v in (*VERDICTS3, "NOT COMPUTABLE")}


def disagreement(p) -> float:
    """Chance that two independent runs with verdict probabilities p differ."""
    return 1.0 - sum(x * x for x in p.values())


def analyse(doc, res, factors, draws, seed=1) -> list[dict]:
    out = []
    for c in doc["claims"]:
        rec = {"id": c["id"], "claim": c.get("claim")}
        try:
            mm = checker.measure(c, res, doc["defaults"])
            rec["verdict"] = mm.judge().verdict
        except (NotComputable, *checker.DEGENERATE) as e:
            rec.update(verdict="NOT COMPUTABLE", reason=str(e), by_factor={})
            out.append(rec)
            continue
        rec["seeds"] = [min(mm.counts), max(mm.counts)] if mm.counts else None
        rec["by_factor"] = {}
        for f in factors:
            # one stream per check and factor: adding a check does not move the others' draws
            rng = np.random.default_rng([seed, len(out), int(round(f * 1000))])
            p = verdict_probabilities(mm, f, draws, rng) if mm.counts else {v: float(v == rec["verdict"]) for v in
                                                                            (*VERDICTS3, "NOT COMPUTABLE")}
            rec["by_factor"][str(f)] = {"p": p, "disagree": disagreement(p)}
        out.append(rec)
    return out


def expected_differences(records, f) -> tuple[float, float]:
    """(expected number of differing verdicts, probability that all agree) at factor f."""
    d = [r["by_factor"][str(f)]["disagree"] for r in records if str(f) in r.get("by_factor", {})]
    return float(sum(d)), float(np.prod([1 - x for x in d]))


def claim_probabilities(records, f) -> dict:
    """Per claim, P(reproduced), P(undecided), P(not reproduced) at factor f: reproduced when
    every check PASSES, not when one FAILS (report.py), the checks' runs taken as independent.
    Checks NOT COMPUTABLE now are left out, as the claims table does."""
    out = {}
    for r in records:
        if r.get("claim") is None or str(f) not in r.get("by_factor", {}):
            continue
        p = r["by_factor"][str(f)]["p"]
        c = out.setdefault(str(r["claim"]), {"all_pass": 1.0, "none_fail": 1.0})
        c["all_pass"] *= p[PASS]
        c["none_fail"] *= 1.0 - p[FAIL]
    return {k: {PASS: c["all_pass"], FAIL: 1.0 - c["none_fail"], INCONCLUSIVE: c["none_fail"] - c["all_pass"]}
            for k, c in out.items()}


def expected_claim_differences(records, f) -> tuple[float, float]:
    """(expected number of claims judged differently by two runs, probability that none is)."""
    d = [disagreement(p) for p in claim_probabilities(records, f).values()]
    return float(sum(d)), float(np.prod([1 - x for x in d]))


def markdown(records, factors, meta) -> str:
    head = " | ".join(f"×{f:g}" for f in factors)
    lines = [
        "# Verdicts that two independent runs would give differently",
        "",
        f"Results: `{meta['results']}`; intervals ± {meta['n_sigma']:g} SE; {meta['draws']} draws per check and seed factor "
        f"(python3 -m paper_checks.stability). ×f: f times the seeds behind each verdict now "
        "(`seeds`, as in checks.md). Each cell: the chance that two independent runs at that "
        "seed count give this check different verdicts.",
        "",
        f"| id | verdict now | seeds | {head} |",
        "|---|---|---|" + "---|" * len(factors),
    ]
    rows = sorted(records, key=lambda r: -max([x["disagree"] for x in r["by_factor"].values()] or [0]))
    for r in rows:
        cells = " | ".join(f"{r['by_factor'][str(f)]['disagree']:.2f}" if str(f) in r["by_factor"] else "—"
                           for f in factors)
        seeds = "—" if not r.get("seeds") else (str(r["seeds"][0]) if r["seeds"][0] == r["seeds"][1]
                                                 else f"{r['seeds'][0]}–{r['seeds'][1]}")
        lines.append(f"| {r['id']} | {r['verdict']} | {seeds} | {cells} |")
    exp = [expected_differences(records, f) for f in factors]
    lines.append("| **expected number that differ** | | | " + " | ".join(f"**{e:.2f}**" for e, _ in exp) + " |")
    lines.append("| **P(all the same)** | | | " + " | ".join(f"**{p:.2f}**" for _, p in exp) + " |")
    cexp = [expected_claim_differences(records, f) for f in factors]
    lines.append("| **claims expected to differ** | | | " + " | ".join(f"**{e:.2f}**" for e, _ in cexp) + " |")
    lines.append("| **P(every claim the same)** | | | " + " | ".join(f"**{p:.2f}**" for _, p in cexp) + " |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="paper_checks.stability", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--results", default="results")
    p.add_argument("--claims", default=str(claims.DEFAULT_CLAIMS))
    p.add_argument("--factors", default="0.5,1,2,4", help="seed counts as multiples of the present ones")
    p.add_argument("--draws", type=int, default=400)
    p.add_argument("--n-sigma", type=float, default=None,
                   help="judge with intervals x ± k SE of this k instead of claims.yaml defaults.n_sigma")
    p.add_argument("--md")
    p.add_argument("--json")
    a = p.parse_args(argv)
    factors = [float(x) for x in a.factors.split(",") if x]
    if not factors or min(factors) <= 0:
        p.error("--factors must be positive numbers")
    doc = claims.load(a.claims)
    if a.n_sigma is not None:
        doc["defaults"]["n_sigma"] = a.n_sigma
    records = analyse(doc, Results(a.results), factors, a.draws)
    meta = {"results": a.results, "draws": a.draws, "factors": factors,
            "n_sigma": doc["defaults"]["n_sigma"]}
    text = markdown(records, factors, meta)
    if a.md:
        open(a.md, "w").write(text)
    if a.json:
        json.dump({"meta": meta, "checks": records}, open(a.json, "w"), indent=1)
    for f in factors:
        e, pall = expected_differences(records, f)
        ce, cp = expected_claim_differences(records, f)
        print(f"paper_checks.stability: ×{f:g} seeds: {e:.2f} verdicts expected to differ between two runs; "
              f"all the same with probability {pall:.2f}; claims: {ce:.2f} expected to differ, "
              f"all the same with probability {cp:.2f}", file=sys.stderr)
    if not a.md:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
