"""python3 -m paper_checks --results results --out results/checks.json --md results/checks.md

Judges every check of claims.yaml on a results tree under its default reading, and under each
alternative of its chosen freedoms (docs/checks.md); --reading NAME=DIR gives the results tree of
config/readings/NAME.yaml for the alternatives that are readings."""
from __future__ import annotations

import argparse
import sys

from . import checker, claims, report, robustness
from .values import FAIL
from .results import Results


def source_revision(res) -> str:
    for name in ("reference", "base"):
        try:
            return str(res.study(name).attrs.get("source", "unknown"))
        except Exception:  # a missing study is reported per claim, not here
            continue
    return "unknown"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="paper_checks", description=__doc__)
    p.add_argument("--results", default="results", help="the results/ folder")
    p.add_argument("--claims", default=str(claims.DEFAULT_CLAIMS))
    p.add_argument("--out", default="results/checks.json")
    p.add_argument("--md", default="results/checks.md")
    p.add_argument("--strict", action="store_true", help="exit 1 if any claim FAILs")
    p.add_argument("--n-sigma", type=float, default=None,
                   help="override claims.yaml defaults.n_sigma (k of the intervals x ± k SE)")
    p.add_argument("--reading", action="append", default=[], metavar="NAME=DIR",
                   help="results tree of config/readings/NAME.yaml, for the alternatives that are that reading")
    p.add_argument("--no-alternatives", action="store_true",
                   help="judge the defaults only (no robustness column)")
    a = p.parse_args(argv)
    doc = claims.load(a.claims)
    if a.n_sigma is not None:
        doc["defaults"]["n_sigma"] = a.n_sigma
    res = Results(a.results)
    records = checker.run(doc, res)
    if not a.no_alternatives:
        readings = {}
        for item in a.reading:
            name, _, path = item.partition("=")
            if not path:
                p.error(f"--reading {item!r}: expected NAME=DIR")
            readings[name] = Results(path)
        robustness.attach(records, doc, res, readings)
    meta = {"results": a.results, "source": source_revision(res),
            "n_sigma": doc["defaults"]["n_sigma"], "n_sigma_reason": doc["defaults"]["n_sigma_reason"]}
    report.write_json(a.out, records, meta)
    report.write_markdown(a.md, records, meta)
    s = report.summary(records)
    print(f"paper_checks: {report.summary_line(s)} -> {a.out}, {a.md}", file=sys.stderr)
    return 1 if a.strict and s[FAIL] else 0


if __name__ == "__main__":
    sys.exit(main())
