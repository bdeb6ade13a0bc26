"""Claim 15's steady-state checks: the drift of v_t over the blocks, with the seeds' spread.

A trend test that passes when the trend is not significant lets a noisy run pass; these tests
pin the equivalence reading (claims.yaml steady_*): the change must be shown small."""
import json

import numpy as np
import pytest
import xarray as xr

import synthetic_results as synthetic
from paper_checks import checker, claims
from paper_checks.results import Results
from shearcell_analysis.contract import write_dataset
from shearcell_analysis.studies import make_study

DEFAULTS = {"n_sigma": 2, "n_sigma_reason": "test"}
BLOCKS = 5
REVOLUTION = 2 * np.pi / 0.1          # s, the synthetic config's inner ring at 0.1 s-1


def _claim(cid="steady_reference_shear_zone"):
    return next(c for c in claims.load()["claims"] if c["id"] == cid)


def _reduced(path, drift, seed, noise=0.0, level=0.15, block_revolutions=1.0):
    """One run whose shear-zone v_t changes linearly by `drift` (relative) from block 0 to the
    last, with Gaussian block noise of relative size `noise`; blocks of `block_revolutions`
    revolutions each from the end of the first."""
    r = np.linspace(0.0, 4.0, 9)
    b = np.arange(BLOCKS)
    rng = np.random.default_rng(seed)
    line = level * (1 + drift * (b / (BLOCKS - 1) - 0.5))
    block = line[:, None] * (1 + noise * rng.standard_normal((BLOCKS, 1))) * np.ones(r.size)
    ds = xr.Dataset(coords={"r": ("r", r), "block": ("block", b)})
    ds["vt_mean"] = ("r", np.full(r.size, level), {"units": "1", "long_name": "v_t"})
    ds["vt_block"] = (("block", "r"), block, {"units": "1", "long_name": "v_t per block"})
    ds["block_start"] = ("block", REVOLUTION * (1 + block_revolutions * b), {"units": "s", "long_name": "block start"})
    ds.attrs["config"] = json.dumps({**synthetic.config(), "seed": seed})
    write_dataset(ds, path, "test")
    return str(path)


def _world(root, drifts, noise=0.0, block_revolutions=1.0):
    (root / "studies").mkdir(parents=True, exist_ok=True)
    paths = [_reduced(root / f"ref_{k}.nc", d, k + 1, noise, block_revolutions=block_revolutions)
             for k, d in enumerate(drifts)]
    desc = {"name": "reference", "figures": [], "description": "", "parameter": None,
            "values": [None], "run_ids": [[f"ref-s{k}" for k in range(len(drifts))]],
            "seeds": [[k + 1 for k in range(len(drifts))]]}
    write_dataset(make_study(paths, desc), root / "studies" / "reference.nc", "test")
    return Results(root)


def test_the_drift_is_the_relative_change_along_the_line(tmp_path):
    o = checker.evaluate(_claim(), _world(tmp_path, [-0.3, -0.3, -0.3]), DEFAULTS)
    assert o.value == pytest.approx(-0.3, rel=1e-9)
    assert o.verdict == "FAIL"


def test_a_steady_ensemble_passes(tmp_path):
    o = checker.evaluate(_claim(), _world(tmp_path, [0.01, -0.01, 0.0, 0.005]), DEFAULTS)
    assert abs(o.value) < 0.01 and o.verdict == "PASS"
    assert o.seeds == [4, 4] and o.error_source == "seed spread and time blocks"


def test_seeds_that_drift_apart_are_not_a_steady_state(tmp_path):
    """Each seed drifts by ±20%, the mean by none: a trend |t| of the seed-mean blocks would
    be 0 and PASS; the seeds' spread of the drift makes it undecided."""
    drifts = [0.2, -0.2, 0.0]
    o = checker.evaluate(_claim(), _world(tmp_path, drifts), DEFAULTS)
    assert o.value == pytest.approx(0.0, abs=1e-12)
    assert o.err == pytest.approx(np.std(drifts, ddof=1) / np.sqrt(3), rel=1e-6)
    assert o.verdict == "INCONCLUSIVE"


def test_noise_alone_cannot_pass(tmp_path):
    """One seed with large block noise and no drift: the line's error is wide, so the check
    stays undecided instead of passing for want of a significant trend."""
    o = checker.evaluate(_claim(), _world(tmp_path, [0.0], noise=0.2), DEFAULTS)
    assert o.err > 0.05 and o.verdict in ("INCONCLUSIVE", "FAIL")


def test_blocks_inside_one_revolution_cannot_test_after_the_first_revolution(tmp_path):
    """A 2-revolution run cut into five blocks of its second revolution: however steady, it
    cannot show 'after the first revolution … no systematic change' (whole revolutions are
    compared), so the check is NOT COMPUTABLE and says why; the same blocks a revolution long
    are judged."""
    short = checker.evaluate(_claim(), _world(tmp_path / "short", [0.0, 0.0], block_revolutions=0.2), DEFAULTS)
    assert short.verdict == "NOT COMPUTABLE" and "whole revolutions" in short.reason
    whole = checker.evaluate(_claim(), _world(tmp_path / "whole", [0.0, 0.0], block_revolutions=1.0), DEFAULTS)
    assert whole.verdict == "PASS"


def test_the_base_study_of_two_revolutions_is_not_computable(tmp_path):
    root = synthetic.paper_world(tmp_path)
    o = checker.evaluate(_claim("steady_base_far_field"), Results(root), DEFAULTS)
    assert o.verdict == "NOT COMPUTABLE" and "0.10 revolutions" in o.reason


def test_every_steady_check_reads_the_drift():
    steady = [c for c in claims.load()["claims"] if c["id"].startswith("steady_")]
    assert len(steady) == 3
    for c in steady:
        assert c["quantity"]["name"] == "block_drift"
        assert c["relation"] == {"type": "close", "value": 0.0, "abs_tol": 0.1}
