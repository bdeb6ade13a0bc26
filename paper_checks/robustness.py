"""The verdict of every check under each alternative of its chosen freedoms (paper_checks/
freedoms.py), one freedom at a time, the others at their defaults: a verdict is robust when every
alternative gives it too. The default is what the checks table and the claim count report; an
alternative never replaces it, whatever it gives (docs/checks.md).

An alternative that is a reading (a reduction of another config) is judged on that reading's
results tree when one is given (`--reading NAME=DIR`), and is otherwise listed as not run: such
a verdict is not called robust, since not every alternative was judged.
"""
from __future__ import annotations

from . import checker, freedoms
from .values import NOT_COMPUTABLE

NOT_RUN = "not run"


def judge(claim, alt, res, defaults, readings) -> dict:
    if alt.reading:
        other = readings.get(alt.reading)
        if other is None:
            return {"freedom": alt.freedom, "label": alt.label, "verdict": NOT_RUN, "ours": "",
                    "reason": f"needs the results tree of config/readings/{alt.reading}.yaml (--reading {alt.reading}=DIR)"}
        o = checker.evaluate(claim, other, defaults)
    else:
        o = checker.evaluate(alt.apply(claim), res, defaults)
    return {"freedom": alt.freedom, "label": alt.label, "verdict": o.verdict, "ours": o.ours,
            "reason": o.reason if o.verdict == NOT_COMPUTABLE else ""}


def summarise(verdict, alts) -> dict:
    """robust: True when every alternative was judged and gave the default's verdict; flips: the
    alternatives that gave another; not_run: readings without a results tree."""
    flips = [a for a in alts if a["verdict"] not in (verdict, NOT_RUN)]
    not_run = [a for a in alts if a["verdict"] == NOT_RUN]
    return {"robust": not flips and not not_run,
            "flipped_by": [f"{a['label']} → {a['verdict']}" for a in flips],
            "not_run": [a["label"] for a in not_run]}


def attach(records, doc, res, readings=None):
    """Add `alternatives`, `robust`, `flipped_by` and `not_run` to each checker record."""
    readings = readings or {}
    by_id = {c["id"]: c for c in doc["claims"]}
    for r in records:
        claim = by_id[r["id"]]
        alts = [judge(claim, a, res, doc["defaults"], readings)
                for a in freedoms.all_alternatives(claim, doc.get("rules", {}))]
        r["alternatives"] = alts
        r.update(summarise(r["verdict"], alts))
    return records


def cell(r) -> str:
    """The checks table's robustness column."""
    if "robust" not in r:
        return "—"
    if not r["alternatives"]:
        return "robust (no chosen freedom)"
    parts = []
    if r["flipped_by"]:
        parts.append("flipped by " + "; ".join(r["flipped_by"]))
    if r["not_run"]:
        parts.append("not run: " + "; ".join(r["not_run"]))
    return "; ".join(parts) if parts else f"robust ({len(r['alternatives'])} alternatives)"
