"""The verdict under each alternative of a check's chosen freedoms (paper_checks.robustness): a
verdict that an alternative flips is reported as such, the default stays the verdict, a reading
without its results tree is not run, and the claims count robustly only what every alternative
reproduces."""
import copy
import json
import subprocess
import sys
from pathlib import Path

import pytest

import synthetic_results as synthetic
from paper_checks import checker, claims, report, robustness
from paper_checks.results import Results

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    return Results(synthetic.paper_world(tmp_path_factory.mktemp("robust")))


def shear_check(bound, alternatives):
    """The first layer of the reference run against a threshold, with alternative thresholds."""
    return {"id": "t", "claim": 4, "section": "IV A", "figure": "5", "paper": "test",
            "quantity": {"name": "vt_band", "args": {"src": {"study": "reference"}, "r_range": [0.0, 1.0]}},
            "relation": {"type": "at_least", "bound": bound}, "tolerance_reason": "a test bound",
            "freedoms": [{"name": "threshold", "kind": "bound", "rule": "shears", "at": "relation.bound",
                          "default": bound, "reason": "a test bound", "alternatives": alternatives},
                         {"name": "contacts", "kind": "comparison", "rule": "force_contacts",
                          "alternatives": [{"label": "another reduction", "reading": "elsewhere"}]}]}


def doc_with(claim):
    d = copy.deepcopy(claims.load())
    d["claims"] = [claim]
    return d


def test_an_alternative_that_flips_the_verdict_is_named_and_the_default_stays(world):
    level = checker.evaluate(shear_check(0.1, []), world, {"n_sigma": 2}).value
    claim = shear_check(0.5 * level, [0.25 * level, 2.0 * level])
    doc = doc_with(claim)
    records = checker.run(doc, world)
    robustness.attach(records, doc, world, {})
    r = records[0]
    assert r["verdict"] == "PASS"                                  # the default decides
    assert r["robust"] is False
    assert r["flipped_by"] == [f"threshold {2.0 * level:g} → FAIL"]
    assert r["not_run"] == ["another reduction"]
    assert "flipped by threshold" in robustness.cell(r) and "not run: another reduction" in robustness.cell(r)


def test_a_reading_is_judged_on_its_own_results_tree(world, tmp_path):
    """The reading's tree: a reference whose first layer barely moves; the check judged there
    FAILs, so the reading flips it."""
    from shearcell_analysis import contract
    level = checker.evaluate(shear_check(0.1, []), world, {"n_sigma": 2}).value
    doc = doc_with(shear_check(0.5 * level, [0.25 * level]))
    ds = synthetic.reduced_run(amplitude=0.001, run_id="ref")
    ds.attrs["study"] = "reference"
    (tmp_path / "studies").mkdir()
    contract.write_dataset(ds, tmp_path / "studies" / "reference.nc", "tests/test_checks_robustness.py")
    records = checker.run(doc, world)
    robustness.attach(records, doc, world, {"elsewhere": Results(tmp_path)})
    r = records[0]
    assert r["not_run"] == [] and r["flipped_by"] == ["another reduction → FAIL"] and r["robust"] is False


def test_robust_when_every_alternative_agrees(world):
    level = checker.evaluate(shear_check(0.1, []), world, {"n_sigma": 2}).value
    claim = shear_check(0.5 * level, [0.25 * level, 0.75 * level])
    claim["freedoms"].pop()                                        # no reading
    doc = doc_with(claim)
    records = checker.run(doc, world)
    robustness.attach(records, doc, world, {})
    assert records[0]["robust"] is True and records[0]["flipped_by"] == []
    assert robustness.cell(records[0]) == "robust (2 alternatives)"


def test_claims_are_counted_under_the_defaults_and_robustly_apart():
    rec = lambda cid, n, v, robust: {"id": cid, "claim": n, "verdict": v, "robust": robust}
    rows = report.claim_summary([rec("a", 1, "PASS", True), rec("b", 1, "PASS", False),
                                 rec("c", 2, "PASS", True), rec("d", 3, "FAIL", True)])
    assert [r["status"] for r in rows] == ["reproduced", "reproduced", "not reproduced"]
    assert [r["robust"] for r in rows] == [False, True, False]
    assert rows[0]["not_robust"] == ["b"]
    line = report.claims_line(rows)
    assert line.startswith("2 of 3 claims reproduced") and "1 of 3 reproduced robustly" in line


def test_the_checks_table_carries_the_robustness_column(tmp_path):
    root = synthetic.paper_world(tmp_path)
    out, md = root / "checks.json", root / "checks.md"
    subprocess.run([sys.executable, "-m", "paper_checks", "--results", str(root), "--out", str(out),
                    "--md", str(md)], check=True, cwd=REPO, capture_output=True, text=True)
    doc = json.loads(out.read_text())
    rec = {r["id"]: r for r in doc["claims"]}
    assert all("robust" in r and "alternatives" in r for r in rec.values())
    # every alternative the file lists was judged
    c = next(c for c in claims.load()["claims"] if c["id"] == "force_tail_exponent_fit")
    assert len(rec["force_tail_exponent_fit"]["alternatives"]) == len(
        [a for fr in c["freedoms"] for a in robustness.freedoms.alternatives(fr, claims.load()["rules"])])
    text = md.read_text()
    assert "| robustness |" in text and "reproduced robustly" in text
    assert doc["robust_summary"]["total"] == sum(r["robust"] for r in rec.values())
