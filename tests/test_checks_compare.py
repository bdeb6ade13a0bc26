"""Claims counted from their checks, and the comparison of two runs' verdicts
(paper_checks/report.py claim_summary, paper_checks/compare.py)."""
import json

import pytest

from paper_checks import compare, report


def rec(id, claim, verdict, seeds=(4, 4)):
    return {"id": id, "claim": claim, "figure": "1", "paper": "", "ours": "1.0", "expected": "",
            "verdict": verdict, "reason": "", "seeds": list(seeds) if seeds else None,
            "seeds_to_decide": 9 if verdict == "INCONCLUSIVE" else None,
            "projected": "PASS" if verdict == "INCONCLUSIVE" else None}


RECORDS = [rec("a1", 1, "PASS"), rec("a2", 1, "PASS"),
           rec("b1", 2, "PASS"), rec("b2", 2, "FAIL"),
           rec("c1", 3, "INCONCLUSIVE"), rec("c2", 3, "PASS"),
           rec("d1", 4, "NOT COMPUTABLE", None),
           rec("e1", 5, "FAIL"), rec("e2", 5, "INCONCLUSIVE"),
           rec("x1", "experiment", "FAIL")]


def test_a_claim_is_reproduced_only_when_every_check_passes():
    rows = {r["claim"]: r for r in report.claim_summary(RECORDS)}
    assert sorted(rows) == [1, 2, 3, 4, 5]          # the experiment's claims are not counted
    assert rows[1]["status"] == "reproduced"
    assert rows[2]["status"] == "not reproduced" and rows[2]["not_passing"] == ["b2"]
    assert rows[3]["status"] == "undecided"
    assert rows[4]["status"] == "not computable"
    assert rows[5]["status"] == "not reproduced"     # a FAIL outweighs an INCONCLUSIVE
    assert rows[2]["PASS"] == 1 and rows[2]["FAIL"] == 1 and rows[2]["checks"] == 2
    line = report.claims_line(report.claim_summary(RECORDS))
    assert line.startswith("1 of 5 claims reproduced") and "2 not reproduced" in line and "1 undecided" in line


def test_checks_files_carry_the_claims(tmp_path):
    js, md = tmp_path / "c.json", tmp_path / "c.md"
    report.write_json(js, RECORDS, {"results": "r"})
    report.write_markdown(md, RECORDS, {"results": "r", "n_sigma": 2})
    doc = json.loads(js.read_text())
    assert [c["status"] for c in doc["claim_summary"]][:2] == ["reproduced", "not reproduced"]
    text = md.read_text()
    assert "1 of 5 claims reproduced" in text and "## Claims" in text
    assert "| 2 | 2 | 1 | 1 | 0 | 0 | not reproduced | — | b2 | — |" in text


def write(path, records, source="x"):
    report.write_json(path, records, {"results": str(path.parent), "source": source})
    return path


def test_same_verdicts_exit_0_and_say_so(tmp_path):
    a = write(tmp_path / "a.json", RECORDS)
    b = write(tmp_path / "b.json", [dict(r, ours="2.0") for r in RECORDS])   # values may differ
    assert compare.main([str(a), str(b), "--md", str(tmp_path / "cmp.md")]) == 0
    text = (tmp_path / "cmp.md").read_text()
    assert f"**{len(RECORDS)} of {len(RECORDS)} verdicts the same**." in text
    assert "**no**" not in text


def test_a_flipped_verdict_exits_1_and_is_named(tmp_path, capsys):
    a = write(tmp_path / "a.json", RECORDS)
    flipped = [dict(r, verdict="PASS") if r["id"] == "b2" else r for r in RECORDS]
    b = write(tmp_path / "b.json", flipped)
    assert compare.main([str(a), str(b), "--names", "s0,s100"]) == 1
    out = capsys.readouterr().out
    assert "differ: b2 (contradict)" in out and "**1 contradict**" in out
    assert "| b2 | 2 | **FAIL** (4) | 1.0 | **PASS** (4) | 1.0 | **no**: contradict |" in out
    assert "| 2 | not reproduced | reproduced | **no** |" in out      # the claim flips with it
    assert "s0" in out and "s100" in out


def test_different_check_sets_exit_2(tmp_path):
    a = write(tmp_path / "a.json", RECORDS)
    b = write(tmp_path / "b.json", RECORDS[:-1])
    assert compare.main([str(a), str(b)]) == 2
    with pytest.raises(SystemExit):
        compare.main([str(a)])


def test_two_revisions_are_compared_on_the_checks_both_hold(tmp_path, capsys):
    """A newer revision that added a check and renamed another: --in-both compares the rest, and
    each claim on its common checks (claim 2 loses its FAIL in the newer file, so counting all
    of each file's checks would call a difference that is only the renaming)."""
    a = write(tmp_path / "a.json", RECORDS)
    b = write(tmp_path / "b.json", [r for r in RECORDS if r["id"] != "b2"] + [dict(RECORDS[3], id="b2_new", verdict="PASS"),
                                                                              rec("f1", 6, "PASS")])
    assert compare.main([str(a), str(b)]) == 2
    capsys.readouterr()
    assert compare.main([str(a), str(b), "--in-both"]) == 0
    out = capsys.readouterr().out
    assert f"**{len(RECORDS) - 1} of {len(RECORDS) - 1} verdicts the same**" in out
    assert "In one file only (left out): b2, b2_new, f1." in out
    assert "| 2 | reproduced | reproduced | yes |" in out
    assert "| 6 |" not in out
    flipped = write(tmp_path / "c.json", [dict(r, verdict="FAIL") if r["id"] == "a1" else r for r in RECORDS[:-1]])
    assert compare.main([str(a), str(flipped), "--in-both"]) == 1     # what both hold still decides


def test_a_run_under_way_is_compared_on_what_it_computed(tmp_path, capsys):
    a = write(tmp_path / "a.json", RECORDS)
    partial = [dict(r, verdict="NOT COMPUTABLE") if r["claim"] in (2, 3) else r for r in RECORDS]
    b = write(tmp_path / "b.json", partial)
    assert compare.main([str(a), str(b)]) == 1                       # whole: they differ
    capsys.readouterr()
    assert compare.main([str(a), str(b), "--computable-in-both"]) == 0
    out = capsys.readouterr().out
    assert "**5 of 5 verdicts the same**" in out and "Left out, NOT COMPUTABLE in one or both: 5." in out
    assert "| b2 |" not in out


def test_an_undecided_verdict_is_told_from_a_contradiction(tmp_path, capsys):
    a = write(tmp_path / "a.json", RECORDS)
    undecided = [dict(r, verdict="INCONCLUSIVE") if r["id"] == "b2" else r for r in RECORDS]
    b = write(tmp_path / "b.json", undecided)
    assert compare.main([str(a), str(b)]) == 1                       # still a difference
    out = capsys.readouterr()
    assert "differ: b2 (undecided in one)" in out.out and "**0 contradict**" in out.out
    assert "1 verdicts differ, 0 of them PASS against FAIL" in out.err
    assert compare.contradictions(a, b) == []
    assert [compare.kind_of_difference(*p) for p in (("PASS", "PASS"), ("FAIL", "PASS"),
            ("INCONCLUSIVE", "FAIL"), ("NOT COMPUTABLE", "PASS"))] == [
        "", "contradict", "undecided in one", "computable in one"]


def test_agreeing_on_claims_forgives_a_verdict_undecided_in_one_but_not_a_claim_or_a_contradiction(tmp_path, capsys):
    a = write(tmp_path / "a.json", RECORDS)
    # e2 INCONCLUSIVE -> FAIL: a verdict differs, claim 5 stays not reproduced (e1 FAILs)
    same_claims = write(tmp_path / "b.json", [dict(r, verdict="FAIL") if r["id"] == "e2" else r for r in RECORDS])
    assert compare.main([str(a), str(same_claims)]) == 1
    assert compare.main([str(a), str(same_claims), "--agree-on", "claims"]) == 0
    out = capsys.readouterr()
    assert "**5 of 5 claims the same**." in out.out and "0 claims differ" in out.err
    # b2 FAIL -> INCONCLUSIVE: claim 2 goes from not reproduced to undecided
    other_claim = write(tmp_path / "c.json", [dict(r, verdict="INCONCLUSIVE") if r["id"] == "b2" else r for r in RECORDS])
    assert compare.main([str(a), str(other_claim), "--agree-on", "claims"]) == 1
    out = capsys.readouterr()
    assert "claims the same**; differ: 2." in out.out and "1 claims differ" in out.err
    # the experiment's check FAIL -> PASS: no numbered claim moves, but it is a contradiction
    contradiction = write(tmp_path / "d.json", [dict(r, verdict="PASS") if r["id"] == "x1" else r for r in RECORDS])
    assert compare.main([str(a), str(contradiction), "--agree-on", "claims"]) == 1
    assert "1 of them PASS against FAIL; 0 claims differ" in capsys.readouterr().err


def test_a_numbers_file_compares_as_its_run_was_judged(tmp_path):
    """The book's numbers files (docs/data/numbers.json, a reading's docs/data/readings/NAME.json)
    carry each check's verdict, value and seeds: compare reads them as it reads checks.json, so
    two readings kept in the book compare without their results trees."""
    from workflow.lib import numbers

    a = write(tmp_path / "a.json", RECORDS)
    changed = [dict(r, verdict="PASS") if r["id"] == "b2" else r for r in RECORDS]
    b_checks = write(tmp_path / "b_checks.json", changed)
    b = tmp_path / "b_numbers.json"
    b.write_text(json.dumps({"checks": numbers.checks_numbers(json.loads(b_checks.read_text())),
                             "source": {"revision": "abcdef123456", "profile": "paper", "cpu": "X", "date": "d"}}))
    assert compare.main([str(a), str(b), "--md", str(tmp_path / "cmp.md"), "--agree-on", "claims"]) == 1
    text = (tmp_path / "cmp.md").read_text()
    assert "revision abcdef1, profile paper" in text
    assert "b2 (contradict)" in text
    assert "| c1 | 3 | **INCONCLUSIVE** (4 (≈9 → PASS)) |" in text  # the seeds as its run wrote them
    assert "| 2 | not reproduced | reproduced | **no** |" in text
    with pytest.raises(SystemExit, match="neither a checks.json nor a numbers file"):
        (tmp_path / "x.json").write_text("{}")
        compare.load(tmp_path / "x.json")
