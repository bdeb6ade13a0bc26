"""Claim 13's fabric checks on histograms with a known answer: the bin width fixed by the
expected count per bin (so that one seed's Poisson noise is no peak), the rotation sign of the
per-panel sentence, and 'more homogeneous' judged against the shear zone it is said against."""
import copy

import numpy as np
import pytest

import synthetic_results as synthetic
from paper_checks import checker, claims
from paper_checks.results import Results
from shearcell_analysis.fabric import CANDIDATE_WIDTHS, MIN_EXPECTED, regroup, rule_bin_width

DEFAULTS = {"n_sigma": 2, "n_sigma_reason": "test"}


def claim(cid):
    return copy.deepcopy(next(c for c in claims.load()["claims"] if c["id"] == cid))


def world(tmp_path, fabric, omega_in=0.1):
    """A results tree with a reference run (and its reversed twin) of the given fabric
    histograms: all the fabric checks read."""
    from shearcell_analysis import contract
    (tmp_path / "studies").mkdir(parents=True)
    for name, om in (("reference", omega_in), ("reversed", -omega_in)):
        ds = synthetic.reduced_run(run_id=name, fabric=fabric, omega_in=om)
        ds.attrs["study"] = name
        contract.write_dataset(ds, tmp_path / "studies" / f"{name}.nc", "tests/test_checks_fabric.py")
    return Results(tmp_path)


def test_the_rule_picks_the_narrowest_width_with_a_hundred_per_bin():
    assert rule_bin_width(690) == 30.0          # 10 deg: 38, 20 deg: 77, 30 deg: 115 per bin
    assert rule_bin_width(950) == 20.0          # 20 deg: 106
    assert rule_bin_width(1900) == 10.0
    assert rule_bin_width(50) == max(CANDIDATE_WIDTHS)
    for n in (300, 690, 950, 1900, 5000):
        w = rule_bin_width(n)
        assert n * w / 180 >= MIN_EXPECTED or w == max(CANDIDATE_WIDTHS)
        narrower = [c for c in CANDIDATE_WIDTHS if c < w]
        assert all(n * c / 180 < MIN_EXPECTED for c in narrower)


def test_regrouping_centres_a_bin_on_each_preferred_angle():
    c = synthetic.fabric_angles()
    y = np.arange(c.size, dtype=float)
    for w in CANDIDATE_WIDTHS:
        centres, h = regroup(c, y, w)
        for a in (90.0, 30.0, -30.0):
            assert np.any(np.isclose(centres, a)), (w, a)
        assert h.size == round(180 / w) and h.mean() == pytest.approx(y.mean())


def poisson_triangle(n, seed=5):
    """One seed's histogram of n disks drawn from the shear zone's triangle: a density on the
    5-degree storage bins."""
    rng = np.random.default_rng(seed)
    p = synthetic.triangle_hist(0.3)
    counts = rng.multinomial(n, p / p.sum())
    return counts / (n * 5.0)


def test_one_seeds_poisson_noise_on_5_degree_bins_is_no_triangle(tmp_path):
    """The same disks, a triangle in truth: on 5-degree bins their noise makes extra maxima and
    the peak test fails; on the rule's bins it passes."""
    n = synthetic.FABRIC_COUNT[0]
    fabric = np.stack([poisson_triangle(n), synthetic.triangle_hist(0.0), synthetic.triangle_hist(0.0)])
    res = world(tmp_path, fabric)
    c = claim("fabric_shear_zone_peaks")
    ruled = checker.evaluate(c, res, DEFAULTS)
    assert ruled.verdict == "PASS" and ruled.details["bin_width"] == 30.0
    c["quantity"]["args"]["bin_width"] = 5.0
    fine = checker.evaluate(c, res, DEFAULTS)
    assert fine.verdict == "FAIL" and "other maxima" in fine.reason


def test_more_homogeneous_is_said_against_the_shear_zone(tmp_path):
    """Ring 1 is flatter than the shear zone but not than the outer ring: the sentence holds;
    compared with both rings (the outer one is fabric_outer_peaks's) it would fail."""
    flat = np.full(36, 1 / 180.0)
    middle = synthetic._circular_bumps(synthetic.fabric_angles(), [(90, 0.2), (30, 0.2), (-30, 0.2)])
    res = world(tmp_path, np.stack([synthetic.triangle_hist(0.3), middle, flat]))
    c = claim("fabric_middle_homogeneous")
    o = checker.evaluate(c, res, DEFAULTS)
    assert o.verdict == "PASS", o
    c["quantity"]["args"]["against"] = [0, 2]
    assert checker.evaluate(c, res, DEFAULTS).verdict == "FAIL"


def test_a_ring_with_fewer_disks_is_not_less_homogeneous_for_its_noise():
    """Rings of one flat truth, sampled with 690 and 950 disks, many times: the raw spread makes
    the smaller ring look less homogeneous on average; with the Poisson part removed both
    average to no structure."""
    from paper_checks.quantities.fabric import contrast
    rng = np.random.default_rng(2)
    even = np.full(36, 1 / 36)
    raw = {n: np.mean([contrast(rng.multinomial(n, even) / (n * 5.0), n, "none") ** 2 for _ in range(300)])
           for n in (690, 950)}
    assert raw[690] == pytest.approx(35 / 690, rel=0.15) and raw[950] == pytest.approx(35 / 950, rel=0.15)
    for n in (690, 950):
        c = np.array([contrast(rng.multinomial(n, even) / (n * 5.0), n, "poisson") for _ in range(300)])
        assert abs(np.mean(np.sign(c) * c ** 2)) < 0.1 * 35 / n


def test_the_rotation_sign_follows_the_per_panel_sentence(tmp_path):
    """Fig. 20(a), the wheel counter-clockwise: more axes along +30 than -30, 'the opposite' of
    Fig. 20(d); the reference of that kind passes, and so does the reversed run with the peaks
    swapped; a reference tilted the other way fails."""
    res = Results(synthetic.paper_world(tmp_path / "a"))
    ref = checker.evaluate(claim("fabric_shear_zone_into_rotation"), res, DEFAULTS)
    assert ref.verdict == "PASS" and ref.details["h_plus"] > ref.details["h_minus"]
    rev = checker.evaluate(claim("fabric_reversed_into_rotation"), res, DEFAULTS)
    assert rev.verdict == "PASS" and rev.details["h_minus"] > rev.details["h_plus"]
    wrong = world(tmp_path / "b", np.stack([synthetic.triangle_hist(0.3, sense=-1.0)] * 3))
    assert checker.evaluate(claim("fabric_shear_zone_into_rotation"), wrong, DEFAULTS).verdict == "FAIL"
