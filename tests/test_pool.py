"""Pooling the seed sets of two full runs (paper_checks/pool.py) into one ensemble."""
import json

import numpy as np
import pytest
import xarray as xr

from paper_checks import pool
from shearcell_analysis.contract import open_dataset
from shearcell_analysis.contract import write_dataset
from shearcell_analysis.studies import make_study

PAR = {"name": "mu", "units": "1", "long_name": "Coulomb coefficient"}


def _reduced(path, level, seed):
    r = np.linspace(0.0, 4.0, 9)
    ds = xr.Dataset(coords={"r": ("r", r)})
    ds["vt_mean"] = ("r", np.full(r.size, level), {"units": "1", "long_name": "v_t"})
    ds["vt_mean_err"] = ("r", np.full(r.size, 1e-4), {"units": "1", "long_name": "block error"})
    ds.attrs["config"] = json.dumps({"seed": seed})
    write_dataset(ds, path, "test")


def _root(root, offset, levels, values=(0.5, 1.0)):
    """A results folder with a study 'mu' (one point per value) and 'reference', each point
    seeds offset+1, offset+2 with v_t levels[k] + 0.01 k."""
    (root / "studies").mkdir(parents=True)
    (root / "reduced").mkdir()
    (root / "checks" / "bottom_stop").mkdir(parents=True)
    (root / "checks" / "bottom_stop" / "run.h5").write_text("stop run")
    for name, vals in (("mu", list(values)), ("reference", [None])):
        ids, seeds, paths = [], [], []
        for i, v in enumerate(vals):
            pid = f"{name}{i}"
            ids.append([f"{pid}-s{offset + k + 1}" for k in range(2)])
            seeds.append([offset + k + 1 for k in range(2)])
            for k, rid in enumerate(ids[-1]):
                _reduced(root / "reduced" / f"{rid}.nc", levels[i % len(levels)] + 0.01 * k, offset + k + 1)
                paths.append(str(root / "reduced" / f"{rid}.nc"))
        desc = {"name": name, "figures": [5], "description": name, "parameter": PAR if name == "mu" else None,
                "values": vals, "run_ids": ids, "seeds": seeds}
        write_dataset(make_study(paths, desc), root / "studies" / f"{name}.nc", "test")
    return root


def test_two_seed_sets_pool_into_one_ensemble(tmp_path):
    a = _root(tmp_path / "A", 0, [0.10, 0.20])
    b = _root(tmp_path / "B", 100, [0.14, 0.24])
    written = dict(pool.pool([a, b], tmp_path / "P"))
    assert written == {"mu": [4, 4], "reference": [4]}
    mu = open_dataset(tmp_path / "P" / "studies" / "mu.nc")
    assert mu["seed_count"].values.tolist() == [4, 4]
    assert mu["kernel_seed"].values.tolist() == [[1, 2, 101, 102]] * 2
    # the mean over the four seeds; its error is their spread's, not the time blocks'
    levels = np.array([0.10, 0.11, 0.14, 0.15])
    assert float(mu["vt_mean"].sel(mu=0.5)[0]) == pytest.approx(levels.mean())
    assert float(mu["vt_mean_err"].sel(mu=0.5)[0]) == pytest.approx(levels.std(ddof=1) / 2, rel=1e-6)
    assert open_dataset(tmp_path / "P" / "studies" / "reference.nc")["seed_count"].values == 4
    assert (tmp_path / "P" / "checks" / "bottom_stop" / "run.h5").read_text() == "stop run"


def test_the_same_seeds_twice_are_refused(tmp_path):
    a = _root(tmp_path / "A", 0, [0.1])
    with pytest.raises(pool.PoolError, match="appears in two seed sets"):
        pool.pool([a, a], tmp_path / "P")


def test_different_studies_are_refused(tmp_path):
    a = _root(tmp_path / "A", 0, [0.1])
    b = _root(tmp_path / "B", 100, [0.1], values=(0.5, 0.8))
    with pytest.raises(pool.PoolError, match="values differ"):
        pool.pool([a, b], tmp_path / "P")
    (b / "studies" / "reference.nc").unlink()
    c = _root(tmp_path / "C", 200, [0.1])
    (c / "studies" / "mu.nc").unlink()
    with pytest.raises(pool.PoolError, match="missing"):
        pool.pool([a, c], tmp_path / "Q")
    assert pool.main([str(a), str(c), "--out", str(tmp_path / "R")]) == 2
