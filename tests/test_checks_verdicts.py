"""The checker's three-valued verdicts and seed counts on a synthetic study with a known answer."""
import numpy as np
import pytest
import xarray as xr

from paper_checks import checker, report
from paper_checks.results import Results
from shearcell_analysis.contract import write_dataset

DEFAULTS = {"n_sigma": 2, "n_sigma_reason": "test"}


def write_study(root, level, err_per_point=0.03, seeds=3, aggregated=True):
    """A one-run study 'reference' whose v_t is flat at `level` over r in [0, 4] (9 points), each
    point with standard error err_per_point, so the band mean over [0, 4] has error err/3."""
    (root / "studies").mkdir(parents=True, exist_ok=True)
    r = np.linspace(0.0, 4.0, 9)
    ds = xr.Dataset(coords={"r": ("r", r)})
    ds["vt_mean"] = ("r", np.full(r.size, level))
    ds["vt_mean_err"] = ("r", np.full(r.size, err_per_point))
    if aggregated:
        for v in ("vt_mean", "vt_mean_err"):
            ds[v].attrs["seed_aggregate"] = "mean" if v == "vt_mean" else "standard error"
    if seeds is not None:
        ds["seed_count"] = ((), seeds)
    write_dataset(ds, root / "studies" / "reference.nc", "test")
    return Results(root)


CLAIM = {"id": "t", "claim": 3, "figure": "9", "paper": "test",
         "quantity": {"name": "vt_band", "args": {"src": {"study": "reference"}, "r_range": [0.0, 4.0]}},
         "relation": {"type": "at_least", "bound": 0.1}, "tolerance_reason": "test"}


@pytest.mark.parametrize("level, verdict, needed, projected", [
    (0.13, "PASS", None, None),            # [0.11, 0.15] above 0.1
    (0.07, "FAIL", None, None),            # [0.05, 0.09] below
    (0.115, "INCONCLUSIVE", 6, "PASS"),    # [0.095, 0.135]: 3 * (0.02 / 0.015)^2 = 5.3 -> 6 seeds
    (0.088, "INCONCLUSIVE", 9, "FAIL"),    # [0.068, 0.108]: 3 * (0.02 / 0.012)^2 = 8.3 -> 9 seeds
])
def test_verdict_and_seeds_to_decide(tmp_path, level, verdict, needed, projected):
    o = checker.evaluate(CLAIM, write_study(tmp_path, level), DEFAULTS)
    assert o.value == pytest.approx(level) and o.err == pytest.approx(0.01)
    assert o.verdict == verdict
    assert o.seeds == [3, 3]
    assert o.seeds_to_decide == needed and o.projected == projected
    if verdict == "INCONCLUSIVE":
        assert f"about {needed} seeds" in o.reason


def test_seed_count_of_a_study_without_seeds_and_of_single_seed_variables(tmp_path):
    o = checker.evaluate(CLAIM, write_study(tmp_path / "a", 0.115, seeds=None), DEFAULTS)
    assert o.seeds == [1, 1] and o.error_source == "time blocks of one run"
    # 3 seeds in the file, but the variables read are not seed-aggregated: one seed's data
    o = checker.evaluate(CLAIM, write_study(tmp_path / "b", 0.115, aggregated=False), DEFAULTS)
    assert o.seeds == [1, 1]


def test_deterministic_checks_show_no_seed_count(tmp_path):
    claim = {**CLAIM, "quantity": {"name": "derived_contact",
                                   "args": {"key": "t_c", "study": "reference"}}}
    res = write_study(tmp_path, 0.1)
    ds = res.study("reference")
    ds.attrs["derived"] = '{"pairs": {"small-small": {"t_c": 0.0024}}}'
    o = checker.evaluate({**claim, "relation": {"type": "close", "value": 0.0024, "rel_tol": 0.05}}, res, DEFAULTS)
    assert o.verdict == "PASS" and o.seeds is None
    assert report.seeds_cell({"verdict": o.verdict, "seeds": o.seeds}) == "—"


def test_report_shows_the_seeds_behind_each_verdict(tmp_path):
    res = write_study(tmp_path, 0.115)
    records = checker.run({"defaults": DEFAULTS, "claims": [CLAIM]}, res)
    md = tmp_path / "checks.md"
    report.write_markdown(md, records, {"n_sigma": 2, "results": str(tmp_path)})
    text = md.read_text()
    assert "0 PASS, 0 FAIL, 1 INCONCLUSIVE, 0 NOT COMPUTABLE of 1 checks." in text
    assert "| **INCONCLUSIVE** | 3 (≈6 → PASS) |" in text
    assert report.seeds_cell({"verdict": "PASS", "seeds": [2, 4]}) == "2–4"


# ---- seeds in study files: the jackknife over seeds, end to end ----------------------------

import json  # noqa: E402

from shearcell_analysis.studies import make_study  # noqa: E402


def _reduced(path, level, block_err=1e-4, seed=1):
    r = np.linspace(0.0, 4.0, 9)
    ds = xr.Dataset(coords={"r": ("r", r)})
    # a seed shifts the whole profile: its effect is correlated across r
    ds["vt_mean"] = ("r", np.full(r.size, level), {"units": "1", "long_name": "v_t"})
    ds["vt_mean_err"] = ("r", np.full(r.size, block_err), {"units": "1", "long_name": "block error"})
    ds.attrs["config"] = json.dumps({"seed": seed})
    write_dataset(ds, path, "test")
    return str(path)


def _study(root, name, points, par=None):
    """points: list of (value, [levels per seed]) -> results/studies/<name>.nc via make_study."""
    (root / "studies").mkdir(parents=True, exist_ok=True)
    paths, ids, seeds = [], [], []
    for value, levels in points:
        ids.append([f"{name}{value}s{k}" for k in range(len(levels))])
        seeds.append([k + 1 for k in range(len(levels))])
        paths += [_reduced(root / f"{name}_{value}_{k}.nc", lv, seed=k + 1) for k, lv in enumerate(levels)]
    desc = {"name": name, "figures": [], "description": "", "parameter": par,
            "values": [v for v, _ in points], "run_ids": ids, "seeds": seeds}
    write_dataset(make_study(paths, desc), root / "studies" / f"{name}.nc", "test")
    return Results(root)


def test_single_point_jackknife_sees_the_correlated_seed_effect(tmp_path):
    levels = [0.10, 0.13, 0.11, 0.14]
    res = _study(tmp_path, "reference", [(None, levels)])
    o = checker.evaluate(CLAIM, res, DEFAULTS)
    s = np.std(levels, ddof=1)
    # per point the combined SE is s/2; averaging 9 points as if independent would give s/6;
    # the seed effect moves all of them together, and the jackknife says s/2
    assert o.value == pytest.approx(np.mean(levels))
    assert o.err == pytest.approx(s / 2, rel=1e-6)
    assert o.seeds == [4, 4] and o.error_source == "seed spread and time blocks"


def test_two_points_with_different_seed_counts(tmp_path):
    par = {"name": "mu", "units": "1", "long_name": "mu", "keys": []}
    a, b = [0.30, 0.34, 0.29], [0.20, 0.26]
    res = _study(tmp_path, "mu", [(1.0, a), (0.05, b)], par)
    ds = res.study("mu")
    assert ds["seed_count"].values.tolist() == [3, 2]
    assert ds["kernel_seed"].values.tolist() == [[1, 2, 3], [1, 2, -1]]
    assert ds["vt_mean_by_seed"].dims == ("mu", "seed", "r")
    claim = {**CLAIM, "quantity": {"name": "vt_difference", "args": {
        "a": {"study": "mu", "select": {"mu": 1.0}}, "b": {"study": "mu", "select": {"mu": 0.05}},
        "r_range": [0.0, 4.0]}}, "relation": {"type": "at_least", "bound": 0.0, "strict": True}}
    o = checker.evaluate(claim, res, DEFAULTS)
    # a difference of two independent means: var = S_a²/3 + S_b²/2 (stratified jackknife, exact)
    want = np.sqrt(np.var(a, ddof=1) / 3 + np.var(b, ddof=1) / 2)
    assert o.value == pytest.approx(np.mean(a) - np.mean(b))
    assert o.err == pytest.approx(want, rel=1e-6)
    assert o.seeds == [2, 3] and o.verdict == "PASS"


def test_without_seed_copies_the_propagated_error_stands(tmp_path):
    res = _study(tmp_path, "reference", [(None, [0.12])])
    o = checker.evaluate(CLAIM, res, DEFAULTS)
    assert o.err == pytest.approx(1e-4 / 3) and o.seeds == [1, 1]
