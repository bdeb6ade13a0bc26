"""claims.yaml and data/experiment.csv: valid, complete, and honest by construction."""
import re

import pytest

from paper_checks import claims, experiment_data as experiment
from paper_checks.quantities import QUANTITIES
from paper_checks.relations import RELATIONS


@pytest.fixture(scope="module")
def doc():
    return claims.load()


def test_every_claim_of_the_paper_is_stated_placed_and_covered(doc):
    """The claims carry their text and their place in the paper in the file, keyed by number,
    and every one has a check."""
    keys = set(doc["paper_claims"])
    assert keys == set(range(1, 16)) | {"experiment"}
    for n, c in doc["paper_claims"].items():
        assert c["text"] and c["section"], n
    covered = {c["claim"] for c in doc["claims"]}
    assert covered == keys
    for c in doc["claims"]:
        assert c["section"], c["id"]


def test_every_claim_names_a_registered_quantity_and_relation(doc):
    for c in doc["claims"]:
        assert c["quantity"]["name"] in QUANTITIES, c["id"]
        assert c["relation"]["type"] in RELATIONS, c["id"]


def test_every_tolerance_has_a_reason(doc):
    ids = {c["id"] for c in doc["claims"]}
    for c in doc["claims"]:
        reason = c["tolerance_reason"]
        m = re.match(r"As (\w+)", reason)
        if m:  # a reason by reference must point at a claim that has one
            assert m.group(1) in ids and m.group(1) != c["id"], c["id"]
        else:
            assert len(reason.split()) >= 5, c["id"]


def test_experimental_references_resolve(doc):
    def refs(v):
        if isinstance(v, dict) and set(v) == {"experiment"}:
            yield v["experiment"]
        elif isinstance(v, (list, dict)):
            for x in (v.values() if isinstance(v, dict) else v):
                yield from refs(x)
    for c in doc["claims"]:
        for ref in refs(c["relation"]):
            experiment.value(ref)


def test_experiment_csv_holds_only_stated_values_with_provenance(doc):
    """A value stated in the paper carries the paper's words, which a check quotes too (so the
    quote checker verifies them); an outside source is labelled as one and quotes nothing of the
    paper."""
    rows = experiment.load()
    assert {r["id"] for r in rows} == {"vt_pdf_peak_r1_rest", "vt_pdf_peak_r1_moving", "phi_transition"}
    quoted = " ".join(c.get("paper", "") for c in doc["claims"])
    for r in rows:
        assert r["source"] and r["digitised_by"]
        if r["method"] == "stated in the paper":
            assert r["quote"] and r["quote"] in quoted, r["id"]
        else:
            assert r["method"] == "outside source (not in the paper)" and not r["quote"], r["id"]
    howell = next(r for r in rows if r["id"] == "phi_transition")
    assert howell["method"].startswith("outside source") and "Howell" in howell["source"]


def test_a_row_of_an_outside_source_cannot_pose_as_the_paper(tmp_path):
    import csv
    rows = [dict(r) for r in experiment.load()]
    for r in rows:
        if r["id"] == "phi_transition":
            r["method"] = "stated in the paper"        # the row as it was: "stated in text", no quote
    bad = tmp_path / "experiment.csv"
    with open(bad, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=experiment.COLUMNS)
        w.writeheader()
        w.writerows(rows)
    with pytest.raises(ValueError, match="quotes no words"):
        experiment.load(bad)


def test_compare_profile_chi():
    import numpy as np
    rows = [{"x": str(x), "y": str(0.5 * np.exp(-x)), "uncertainty": "0.01"} for x in (1, 2, 3)]
    r = np.linspace(0, 5, 51)
    chi, n = experiment.compare_profile(r, 0.5 * np.exp(-r), None, rows)
    assert n == 3 and chi < 0.1
    chi_off, _ = experiment.compare_profile(r, 0.5 * np.exp(-r) + 0.05, None, rows)
    assert chi_off == pytest.approx(5.0, rel=0.01)
    from paper_checks.values import NotComputable
    with pytest.raises(NotComputable):
        experiment.compare_profile(r, r, None, [{"x": "1", "y": "1", "uncertainty": ""}])


def test_bad_claims_file_is_rejected(tmp_path):
    bad = tmp_path / "claims.yaml"
    bad.write_text("defaults: {n_sigma: 2, n_sigma_reason: 'two standard errors'}\n"
                   "paper_claims: {}\nfigures: {}\nrules: {}\n"
                   "claims:\n- {id: x, claim: 1, section: II, figure: '1', paper: 'abc', "
                   "quantity: {name: nope}, relation: {type: close}, tolerance_reason: 'because of reasons', "
                   "freedoms: [{name: bound, kind: bound, fixed_by: 'the words of the paper'}]}\n")
    with pytest.raises(ValueError, match="unknown quantity"):
        claims.load(bad)
    # a claim without its tolerance's reason, valid otherwise: refused for that reason alone
    # (`pytest.raises(Exception)` on the file above passed for the unknown quantity instead)
    bad.write_text(bad.read_text().replace("name: nope", "name: stopping_time")
                   .replace(", tolerance_reason: 'because of reasons'", ""))
    with pytest.raises(ValueError, match=r"claims/0 \(claim x\): 'tolerance_reason' is a required property"):
        claims.load(bad)


def test_rms_steep_then_slow_reads_fig12_as_drawn(doc):
    """The claim as claims.yaml writes it (linear slopes, bound 2): the steep-then-slow profile
    of a linear plot passes, a uniform decrease fails, whatever the log-slopes say."""
    import numpy as np
    import xarray as xr
    from paper_checks.values import FAIL, PASS

    c = next(c for c in doc["claims"] if c["id"] == "rms_steep_then_slow")
    assert c["quantity"]["args"]["scale"] == "linear" and c["relation"]["bound"] == 2.0

    class Profiles:
        def __init__(self, y):
            self.da = xr.DataArray(y, dims="r", coords={"r": r})

        def var(self, study, name, select=None):
            return self.da

    r = np.linspace(0.2, 20, 50)
    rel = {k: v for k, v in c["relation"].items() if k != "type"}
    for y, want in ((0.3 * np.exp(-r / 3.0), PASS), (0.3 - 0.014 * r, FAIL)):
        m = QUANTITIES[c["quantity"]["name"]](Profiles(y), **c["quantity"]["args"])
        assert RELATIONS[c["relation"]["type"]](m, **rel).verdict == want
