"""Do two full runs give the same verdicts? Compares two results/checks.json (or two numbers
files: a run's results/numbers.json, the book's docs/data/numbers.json and its readings'
docs/data/readings/NAME.json), e.g. of the paper run with seed_offset 0 and 100 (README
"Verdicts that hold"), or the literal reading against the jammed one (docs/jammed.md):

    python3 -m paper_checks.compare A/results/checks.json B/results/checks.json --md compare.md

Prints (or writes) a markdown table of every check's verdict and value in both, the claims of
each, and the checks whose verdicts differ. Exit 0 when the runs agree, 1 when they do not, 2
when the two files do not hold the same checks. What agreeing means is --agree-on:

  verdicts  every check's verdict the same (the default; a chance, not a property: a check
            whose value sits on its bound is decided in 4.6 % of runs at any seed count, so
            two runs differ in a verdict or two whatever the seeds, docs/statistics.md §5)
  claims    no check PASSes in one run and FAILs in the other, and every claim has the same
            status (reproduced, not reproduced, undecided): the results a reader takes away

--computable-in-both compares only the checks that are not NOT COMPUTABLE in either (a second
run still under way: the checks of the studies it has finished). --in-both compares the checks
both files hold, and each claim on those checks alone (two revisions of the project, one of
which added, renamed or removed a check): the others are listed, and do not decide the exit.
"""
from __future__ import annotations

import argparse
import json
import sys

from .values import FAIL, INCONCLUSIVE, NOT_COMPUTABLE, PASS
from .report import _cell, claim_summary, claims_line, seeds_cell, summary, summary_line


def load(path):
    """(the file's document, its check records by id), from a run's results/checks.json or from
    a book's numbers file (a run's results/numbers.json, docs/data/numbers.json, a reading's
    docs/data/readings/NAME.json), whose rows carry each check's verdict, value and seeds as the
    run judged them."""
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    if "claims" in doc:
        return doc, {r["id"]: r for r in doc["claims"]}
    if "rows" in (doc.get("checks") or {}):
        src = doc.get("source") or {}
        doc = {**doc, "source": f"revision {str(src.get('revision', 'unknown'))[:7]}, profile {src.get('profile')}, "
                                f"{src.get('cpu')}, {src.get('date')}"}
        return doc, {r["id"]: _numbers_record(r) for r in doc["checks"]["rows"]}
    raise SystemExit(f"paper_checks.compare: {path} is neither a checks.json nor a numbers file")


def _seeds(r):
    """A record's seeds cell: a numbers file's row carries it as its run's report wrote it."""
    return r.get("seeds_text") or seeds_cell(r)


def _numbers_record(row):
    """A numbers row as a check record: its seeds already written as the report writes them."""
    rec = {"id": row["id"], "claim": row["claim"], "verdict": row["verdict"], "ours": row.get("ours"),
           "seeds_text": row.get("seeds")}
    if "robust" in row:
        rec["robust"] = row["robust"]
    return rec


def kind_of_difference(va, vb):
    """'' when the verdicts agree; 'contradict' when one run PASSes what the other FAILs (a
    verdict that is not a result); 'undecided in one' when one is INCONCLUSIVE and the other
    decided (no contradiction, but not yet the same result); 'computable in one' otherwise."""
    if va == vb:
        return ""
    if {va, vb} == {PASS, FAIL}:
        return "contradict"
    if INCONCLUSIVE in (va, vb) and NOT_COMPUTABLE not in (va, vb):
        return "undecided in one"
    return "computable in one"


def compare(a_path, b_path, names=("A", "B"), computable_in_both=False, in_both=False):
    """(markdown lines, ids whose verdicts differ, ids in only one file, ids PASS in one and FAIL
    in the other, claims whose status differs)"""
    (da, a), (db, b) = load(a_path), load(b_path)
    only = sorted(set(a) ^ set(b))
    if in_both:  # the claims too are counted on the common checks
        a = {i: r for i, r in a.items() if i in b}
        b = {i: r for i, r in b.items() if i in a}
    both = [i for i in a if i in b]
    left_out = []
    if computable_in_both:
        left_out = [i for i in both if NOT_COMPUTABLE in (a[i]["verdict"], b[i]["verdict"])]
        both = [i for i in both if i not in left_out]
    differ = [i for i in both if a[i]["verdict"] != b[i]["verdict"]]
    kinds = {i: kind_of_difference(a[i]["verdict"], b[i]["verdict"]) for i in differ}
    contradict = [i for i in differ if kinds[i] == "contradict"]
    na, nb = names
    lines = [f"# Verdicts of two runs: {na} and {nb}", ""]
    for n, d, recs, path in ((na, da, a, a_path), (nb, db, b, b_path)):
        rs = list(recs.values())
        lines.append(f"- **{n}** (`{path}`, source `{d.get('source', 'unknown')}`): {summary_line(summary(rs))} "
                     f"{claims_line(claim_summary(rs))}")
    lines += ["", f"**{len(both) - len(differ)} of {len(both)} verdicts the same**"
              + (f"; differ: {', '.join(f'{i} ({kinds[i]})' for i in differ)}" if differ else "") + "."
              + f" **{len(contradict)} contradict** (PASS in one, FAIL in the other)."
              + (f" In one file only{' (left out)' if in_both else ''}: {', '.join(only)}." if only else "")
              + (f" Left out, NOT COMPUTABLE in one or both: {len(left_out)}." if computable_in_both else ""), ""]
    lines += [f"| id | claim | {na}: verdict (seeds) | {na}: ours ± error | {nb}: verdict (seeds) | {nb}: ours ± error | same |",
              "|---|---|---|---|---|---|---|"]
    for i in both:
        ra, rb = a[i], b[i]
        lines.append("| " + " | ".join(_cell(v) for v in (
            i, ra["claim"], f"**{ra['verdict']}** ({_seeds(ra)})", ra["ours"] or "—",
            f"**{rb['verdict']}** ({_seeds(rb)})", rb["ours"] or "—",
            "yes" if ra["verdict"] == rb["verdict"] else f"**no**: {kinds[i]}")) + " |")
    ca = {c["claim"]: c for c in claim_summary(list(a.values()))}
    cb = {c["claim"]: c for c in claim_summary(list(b.values()))}
    claims = sorted(set(ca) | set(cb))
    if computable_in_both:  # a claim is compared only when all its checks are
        partial = {r["claim"] for i, r in a.items() if i in left_out}
        claims = [n for n in claims if n not in partial]
    lines += ["", f"| claim | {na} | {nb} | same |", "|---|---|---|---|"]
    claims_differ = []
    for n in claims:
        sa, sb = (ca.get(n) or {}).get("status", "—"), (cb.get(n) or {}).get("status", "—")
        lines.append(f"| {n} | {sa} | {sb} | {'yes' if sa == sb else '**no**'} |")
        if sa != sb:
            claims_differ.append(n)
    lines += ["", f"**{len(claims) - len(claims_differ)} of {len(claims)} claims the same**"
              + (f"; differ: {', '.join(str(n) for n in claims_differ)}" if claims_differ else "") + "."]
    return lines, differ, only, contradict, claims_differ


def contradictions(a_path, b_path):
    """The checks one file PASSes and the other FAILs."""
    (_, a), (_, b) = load(a_path), load(b_path)
    return [i for i in a if i in b and kind_of_difference(a[i]["verdict"], b[i]["verdict"]) == "contradict"]


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="paper_checks.compare", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--names", default="A,B", help="labels of the two runs, comma-separated")
    p.add_argument("--md", help="write the table here instead of stdout")
    p.add_argument("--agree-on", choices=("verdicts", "claims"), default="verdicts",
                   help="verdicts: every verdict the same; claims: no PASS against FAIL and "
                        "every claim's status the same")
    p.add_argument("--computable-in-both", action="store_true",
                   help="compare only the checks computable in both (a run still under way)")
    p.add_argument("--in-both", action="store_true",
                   help="compare only the checks both files hold (two revisions of the project); the "
                        "claims on those checks alone")
    args = p.parse_args(argv)
    names = tuple(args.names.split(",", 1)) if "," in args.names else (args.names, "B")
    lines, differ, only, contradict, claims_differ = compare(args.a, args.b, names, args.computable_in_both,
                                                             args.in_both)
    text = "\n".join(lines) + "\n"
    if args.md:
        with open(args.md, "w", encoding="utf-8") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    print(f"paper_checks.compare: {len(differ)} verdicts differ, {len(contradict)} of them PASS against "
          f"FAIL; {len(claims_differ)} claims differ" + (f", {len(only)} checks in one file only" if only else ""),
          file=sys.stderr)
    if only and not args.in_both:
        return 2
    disagree = differ if args.agree_on == "verdicts" else contradict + claims_differ
    return 1 if disagree else 0


if __name__ == "__main__":
    sys.exit(main())
