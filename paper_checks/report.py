"""results/checks.json (machine readable) and results/checks.md (the table people read)."""
from __future__ import annotations

import json
from collections import Counter

from .model import FAIL, NOT_COMPUTABLE, PASS

SCHEMA_ID = "shearcell-paper-checks/1"


def summary(records) -> dict:
    c = Counter(r["verdict"] for r in records)
    return {PASS: c.get(PASS, 0), FAIL: c.get(FAIL, 0), NOT_COMPUTABLE: c.get(NOT_COMPUTABLE, 0),
            "total": len(records)}


def write_json(path, records, meta):
    doc = {"schema": SCHEMA_ID, **meta, "summary": summary(records), "claims": records}
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1, ensure_ascii=False, allow_nan=True)
        f.write("\n")


def _cell(text) -> str:
    return " ".join(str(text or "").split()).replace("|", "\\|")


def write_markdown(path, records, meta):
    s = summary(records)
    lines = [
        "# Paper checks: Schöllmann, PRE 59, 889 (1999)",
        "",
        f"Results: `{meta.get('results')}`; source revision: `{meta.get('source', 'unknown')}`.",
        f"{s[PASS]} PASS, {s[FAIL]} FAIL, {s[NOT_COMPUTABLE]} NOT COMPUTABLE of {s['total']} checks.",
        "",
        "Claim numbers refer to shared/paper/DIGEST.md §5. Errors are standard errors from block",
        "averages where the reduction provides them; a claim is judged against its tolerance",
        f"widened by {meta.get('n_sigma')} such errors. Tolerances and their reasons: paper_checks/claims.yaml.",
        "",
        "| id | claim | figure | paper | ours ± error | expected (tolerance) | verdict | reason / detail |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in records:
        detail = r["reason"]
        if r.get("note"):
            detail = f"{detail} — note: {r['note']}" if detail else f"note: {r['note']}"
        lines.append("| " + " | ".join(_cell(v) for v in (
            r["id"], r["claim"], r["figure"], r["paper"], r["ours"] or "—", r["expected"] or "—",
            f"**{r['verdict']}**", detail)) + " |")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
