"""results/checks.json (machine readable) and results/checks.md (the table people read)."""
from __future__ import annotations

import json
from collections import Counter

from .model import FAIL, INCONCLUSIVE, NOT_COMPUTABLE, PASS, VERDICTS

SCHEMA_ID = "shearcell-paper-checks/2"


def summary(records) -> dict:
    c = Counter(r["verdict"] for r in records)
    return {**{v: c.get(v, 0) for v in VERDICTS}, "total": len(records)}


# What a claim is, from the verdicts of its checks: reproduced only if every check PASSes.
REPRODUCED, NOT_REPRODUCED, UNDECIDED, CLAIM_NOT_COMPUTABLE = (
    "reproduced", "not reproduced", "undecided", "not computable")


def claim_status(verdicts) -> str:
    if verdicts and all(v == PASS for v in verdicts):
        return REPRODUCED
    if FAIL in verdicts:
        return NOT_REPRODUCED
    if INCONCLUSIVE in verdicts:
        return UNDECIDED
    return CLAIM_NOT_COMPUTABLE


def claim_summary(records) -> list:
    """One row per numbered claim of the paper (DIGEST §5), in claim order; the experiment's
    claims (claim "experiment") are not the paper's simulation claims and are left out."""
    by_claim = {}
    for r in records:
        if isinstance(r["claim"], int):
            by_claim.setdefault(r["claim"], []).append(r)
    rows = []
    for n in sorted(by_claim):
        verdicts = [r["verdict"] for r in by_claim[n]]
        rows.append({"claim": n, "status": claim_status(verdicts), "checks": len(verdicts),
                     **{v: verdicts.count(v) for v in VERDICTS},
                     "not_passing": [r["id"] for r in by_claim[n] if r["verdict"] != PASS]})
    return rows


def claims_line(rows) -> str:
    c = Counter(r["status"] for r in rows)
    return (f"{c.get(REPRODUCED, 0)} of {len(rows)} claims reproduced (every check PASS), "
            f"{c.get(NOT_REPRODUCED, 0)} not reproduced (a check FAILs), {c.get(UNDECIDED, 0)} undecided"
            + (f", {c[CLAIM_NOT_COMPUTABLE]} not computable" if c.get(CLAIM_NOT_COMPUTABLE) else "") + ".")


def seeds_cell(r) -> str:
    """The seeds behind a verdict ('4', '2–4' when its study points differ; '—' when nothing
    statistical was read) and, for INCONCLUSIVE, the seeds that would decide it."""
    s = r.get("seeds")
    if not s:
        text = "—"
    else:
        text = f"{s[0]}" if s[0] == s[1] else f"{s[0]}–{s[1]}"
    if r["verdict"] == INCONCLUSIVE:
        need = r.get("seeds_to_decide")
        text += f" (≈{need} → {r.get('projected')})" if need else " (not by seeds)"
    return text


def write_json(path, records, meta):
    doc = {"schema": SCHEMA_ID, **meta, "summary": summary(records), "claim_summary": claim_summary(records),
           "claims": records}
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1, ensure_ascii=False, allow_nan=True)
        f.write("\n")


def _cell(text) -> str:
    return " ".join(str(text or "").split()).replace("|", "\\|")


def summary_line(s) -> str:
    return (f"{s[PASS]} PASS, {s[FAIL]} FAIL, {s[INCONCLUSIVE]} INCONCLUSIVE, "
            f"{s[NOT_COMPUTABLE]} NOT COMPUTABLE of {s['total']} checks.")


def write_markdown(path, records, meta):
    s = summary(records)
    k = meta.get("n_sigma")
    lines = [
        "# Paper checks: Schöllmann, PRE 59, 889 (1999)",
        "",
        f"Results: `{meta.get('results')}`; source revision: `{meta.get('source', 'unknown')}`.",
        summary_line(s),
        claims_line(claim_summary(records)),
        "",
        "Claim numbers refer to shared/paper/DIGEST.md §5. `ours ± error` is the value with its",
        "standard error: the spread between seeds combined with the time blocks of each run",
        "(docs/statistics.md); one seed: time blocks only. Each number stands for the interval",
        f"value ± {k} standard errors (claims.yaml `n_sigma`, unless a claim sets its own). PASS: the claim",
        "holds over the whole interval; FAIL: nowhere in it; INCONCLUSIVE: the interval straddles the",
        "bound. `seeds`: seeds per study point behind the verdict (— : nothing statistical was read);",
        "for INCONCLUSIVE, in brackets, about how many seeds would decide it and how, if the central",
        "values hold and the errors fall as 1/√seeds (paper_checks/README.md). Tolerances and their",
        "reasons: paper_checks/claims.yaml.",
        "",
        "| id | claim | figure | paper | ours ± error | expected (tolerance) | verdict | seeds | reason / detail |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in records:
        detail = r["reason"]
        if r.get("note"):
            detail = f"{detail} — note: {r['note']}" if detail else f"note: {r['note']}"
        lines.append("| " + " | ".join(_cell(v) for v in (
            r["id"], r["claim"], r["figure"], r["paper"], r["ours"] or "—", r["expected"] or "—",
            f"**{r['verdict']}**", seeds_cell(r) if r["verdict"] != NOT_COMPUTABLE else "—",
            detail)) + " |")
    lines += ["", "## Claims", "", "| claim | checks | PASS | FAIL | INCONCLUSIVE | NOT COMPUTABLE | status | not passing |",
              "|---|---|---|---|---|---|---|---|"]
    for c in claim_summary(records):
        lines.append(f"| {c['claim']} | {c['checks']} | {c[PASS]} | {c[FAIL]} | {c[INCONCLUSIVE]} | "
                     f"{c[NOT_COMPUTABLE]} | {c['status']} | {', '.join(c['not_passing']) or '—'} |")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
