"""results/checks.json (machine readable) and results/checks.md (the table people read)."""
from __future__ import annotations

import json
from collections import Counter

from .values import FAIL, INCONCLUSIVE, NOT_COMPUTABLE, PASS, VERDICTS
from .robustness import cell as robustness_cell

SCHEMA_ID = "shearcell-paper-checks/3"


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
    """One row per numbered claim of the paper (claims.yaml `paper_claims`), in claim order; the
    experiment's claims (claim "experiment") are not the paper's simulation claims and are left
    out. `robust`: reproduced, and every check PASSes under every alternative of its chosen
    freedoms (None when the records carry no alternatives)."""
    by_claim = {}
    for r in records:
        if isinstance(r["claim"], int):
            by_claim.setdefault(r["claim"], []).append(r)
    rows = []
    for n in sorted(by_claim):
        verdicts = [r["verdict"] for r in by_claim[n]]
        status = claim_status(verdicts)
        robust = None
        if all("robust" in r for r in by_claim[n]):
            robust = status == REPRODUCED and all(r["robust"] for r in by_claim[n])
        rows.append({"claim": n, "status": status, "checks": len(verdicts),
                     **{v: verdicts.count(v) for v in VERDICTS},
                     "not_passing": [r["id"] for r in by_claim[n] if r["verdict"] != PASS],
                     "robust": robust,
                     "not_robust": [r["id"] for r in by_claim[n] if r.get("robust") is False]})
    return rows


def claims_line(rows) -> str:
    c = Counter(r["status"] for r in rows)
    robust = ""
    if rows and all(r.get("robust") is not None for r in rows):
        robust = (f" {sum(1 for r in rows if r['robust'])} of {len(rows)} reproduced robustly "
                  "(every check PASS under every alternative of its chosen freedoms).")
    return (f"{c.get(REPRODUCED, 0)} of {len(rows)} claims reproduced (every check PASS under the defaults), "
            f"{c.get(NOT_REPRODUCED, 0)} not reproduced (a check FAILs), {c.get(UNDECIDED, 0)} undecided"
            + (f", {c[CLAIM_NOT_COMPUTABLE]} not computable" if c.get(CLAIM_NOT_COMPUTABLE) else "") + "."
            + robust)


def robust_line(records) -> str:
    """How many checks keep their verdict under every alternative ('' without alternatives)."""
    if not records or not all("robust" in r for r in records):
        return ""
    n = sum(1 for r in records if r["robust"])
    by = Counter(r["verdict"] for r in records if r["robust"])
    return (f"{n} of {len(records)} verdicts robust (the same under every alternative of the check's chosen "
            f"freedoms): {by.get(PASS, 0)} PASS, {by.get(FAIL, 0)} FAIL, {by.get(INCONCLUSIVE, 0)} INCONCLUSIVE, "
            f"{by.get(NOT_COMPUTABLE, 0)} NOT COMPUTABLE.")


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
    if records and all("robust" in r for r in records):
        doc["robust_summary"] = summary([r for r in records if r["robust"]])
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1, ensure_ascii=False, allow_nan=True)
        f.write("\n")


def _cell(text) -> str:
    return " ".join(str(text or "").split()).replace("|", "\\|")


def summary_line(s) -> str:
    return (f"{s[PASS]} PASS, {s[FAIL]} FAIL, {s[INCONCLUSIVE]} INCONCLUSIVE, "
            f"{s[NOT_COMPUTABLE]} NOT COMPUTABLE of {s['total']} checks.")


def words(r) -> str:
    """The paper's words of a check, or its outside source, labelled as such."""
    if r.get("paper"):
        return r["paper"]
    o = r.get("outside") or {}
    return f"outside source, {o.get('source', '?')}: {o.get('text', '')}"


def write_markdown(path, records, meta):
    s = summary(records)
    k = meta.get("n_sigma")
    lines = [
        "# Paper checks: Schöllmann, PRE 59, 889 (1999)",
        "",
        f"Results: `{meta.get('results')}`; source revision: `{meta.get('source', 'unknown')}`.",
        summary_line(s),
        robust_line(records),
        claims_line(claim_summary(records)),
        "",
        "Claim numbers are those of paper_checks/claims.yaml `paper_claims`. `ours ± error` is the value with its",
        "standard error: the spread between seeds combined with the time blocks of each run",
        "(docs/statistics.md); one seed: time blocks only. Each number stands for the interval",
        f"value ± {k} standard errors (claims.yaml `n_sigma`, unless a claim sets its own). PASS: the claim",
        "holds over the whole interval; FAIL: nowhere in it; INCONCLUSIVE: the interval straddles the",
        "bound. `seeds`: seeds per study point behind the verdict (— : nothing statistical was read);",
        "for INCONCLUSIVE, in brackets, about how many seeds would decide it and how, if the central",
        "values hold and the errors fall as 1/√seeds (paper_checks/README.md). Tolerances and their",
        "reasons: paper_checks/claims.yaml. `robustness`: the verdict under each alternative of the",
        "check's chosen freedoms, one at a time (docs/checks.md): robust when every one gives the",
        "default's verdict, else the alternatives that flip it.",
        "",
        "| id | claim | figure | paper | ours ± error | expected (tolerance) | verdict | seeds | robustness | reason / detail |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in records:
        detail = r["reason"]
        if r.get("note"):
            detail = f"{detail} — note: {r['note']}" if detail else f"note: {r['note']}"
        lines.append("| " + " | ".join(_cell(v) for v in (
            r["id"], r["claim"], r["figure"], words(r), r["ours"] or "—", r["expected"] or "—",
            f"**{r['verdict']}**", seeds_cell(r) if r["verdict"] != NOT_COMPUTABLE else "—",
            robustness_cell(r), detail)) + " |")
    lines += ["", "## Claims", "", "| claim | checks | PASS | FAIL | INCONCLUSIVE | NOT COMPUTABLE | status | robustly reproduced | not passing | not robust |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for c in claim_summary(records):
        rob = "—" if c["robust"] is None else ("yes" if c["robust"] else "no")
        lines.append(f"| {c['claim']} | {c['checks']} | {c[PASS]} | {c[FAIL]} | {c[INCONCLUSIVE]} | "
                     f"{c[NOT_COMPUTABLE]} | {c['status']} | {rob} | {', '.join(c['not_passing']) or '—'} | "
                     f"{', '.join(c['not_robust']) or '—'} |")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
