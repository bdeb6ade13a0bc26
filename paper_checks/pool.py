"""Pool the seed sets of several full runs into one results folder, for the checks.

Two full runs of the DAG with different `seed_offset` have the same studies and points and
disjoint runs (seeds 1–4 and 101–104, say). Their union is the larger ensemble a user would get
from more seeds per point, without simulating again: each study is rebuilt by make_study from
the reduced runs of both, seed by seed, and paper_checks reads the result as it reads one run's:

  python3 -m paper_checks.pool A/results B/results --out P
  python3 -m paper_checks --results P --out P/checks.json --md P/checks.md

P gets studies/*.nc (written), reduced/ and checks/ (links into the first folder that has each
file); nothing in A or B is changed. A study or point missing from one folder, or a parameter
whose values differ, is an error: pooling different studies would average different physics.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np

from shearcell_analysis.contract import PARAMETER_DIM_ATTR, open_dataset
from shearcell_analysis.reduce import write_netcdf
from shearcell_analysis.studies import make_study


class PoolError(ValueError):
    """Seed sets that cannot be pooled; the message names the study and why."""


def description_of(ds):
    """make_study's description, read back from a study file it wrote."""
    dim = ds.attrs.get(PARAMETER_DIM_ATTR, "")
    ids = json.loads(ds.attrs["run_ids"])
    ids = [e if isinstance(e, list) else [e] for e in ids]
    if dim:
        coord = ds[dim]
        par = {"name": dim, "units": coord.attrs.get("units", "1"),
               "long_name": coord.attrs.get("long_name", dim)}
        values = [float(v) for v in coord.values]
        seeds = [[int(s) for s in row if s >= 0] for row in np.atleast_2d(ds["kernel_seed"].values)]
    else:
        par, values = None, [None]
        seeds = [[int(s) for s in np.atleast_1d(ds["kernel_seed"].values)]]
    return {"name": ds.attrs["study"], "figures": json.loads(ds.attrs.get("figures", "[]")),
            "description": ds.attrs.get("study_description", ""), "parameter": par,
            "values": values, "run_ids": ids, "seeds": seeds}


def pooled_description(descs):
    """One description whose every point holds the runs and seeds of all `descs`, in order."""
    first = descs[0]
    for d in descs[1:]:
        if d["parameter"] != first["parameter"] or not np.allclose(
                np.asarray(d["values"], float), np.asarray(first["values"], float), equal_nan=True):
            raise PoolError(f"study {first['name']}: its parameter or values differ between the "
                            f"seed sets ({first['values']} vs {d['values']})")
    out = dict(first)
    out["run_ids"] = [sum((d["run_ids"][i] for d in descs), []) for i in range(len(first["values"]))]
    out["seeds"] = [sum((d["seeds"][i] for d in descs), []) for i in range(len(first["values"]))]
    for ids, seeds in zip(out["run_ids"], out["seeds"]):
        if len(set(ids)) != len(ids) or len(set(seeds)) != len(seeds):
            raise PoolError(f"study {first['name']}: a run or seed appears in two seed sets "
                            f"({ids}); pool runs of different seed_offset only")
    return out


def _link(src: Path, dst: Path):
    dst.parent.mkdir(parents=True, exist_ok=True)
    if dst.is_symlink() or dst.exists():
        dst.unlink()
    os.symlink(src.resolve(), dst)


def pool(roots, out):
    roots = [Path(r) for r in roots]
    out = Path(out)
    names = sorted({p.stem for r in roots for p in (r / "studies").glob("*.nc")})
    if not names:
        raise PoolError(f"no studies/*.nc under {', '.join(map(str, roots))}")
    written = []
    for name in names:
        files = [r / "studies" / f"{name}.nc" for r in roots]
        missing = [str(f) for f in files if not f.exists()]
        if missing:
            raise PoolError(f"study {name}: missing in {', '.join(missing)}")
        descs = [description_of(open_dataset(f)) for f in files]
        desc = pooled_description(descs)
        paths = []
        for d, root in zip(descs, roots):
            for ids in d["run_ids"]:
                for rid in ids:
                    src = root / "reduced" / f"{rid}.nc"
                    if not src.exists():
                        raise PoolError(f"study {name}: reduced run {src} is missing")
                    _link(src, out / "reduced" / f"{rid}.nc")
        # make_study wants the files point by point, seed by seed, like run_ids
        for i in range(len(desc["values"])):
            for d, root in zip(descs, roots):
                paths += [str(out / "reduced" / f"{rid}.nc") for rid in d["run_ids"][i]]
        ds = make_study(paths, desc)
        target = out / "studies" / f"{name}.nc"
        target.parent.mkdir(parents=True, exist_ok=True)
        write_netcdf(ds, str(target), f"paper_checks.pool: study {name} pooled from "
                     + " ".join(str(f) for f in files))
        written.append((name, [len(i) for i in desc["run_ids"]]))
    for root in roots:   # the checks' own runs (the bottom-friction stop), from the first that has them
        for f in sorted((root / "checks").rglob("*")) if (root / "checks").exists() else []:
            dst = out / "checks" / f.relative_to(root / "checks")
            if f.is_file() and not dst.exists():
                _link(f, dst)
    return written


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m paper_checks.pool", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("roots", nargs="+", help="results/ folders of full runs with different seed_offset")
    ap.add_argument("--out", required=True, help="the pooled results folder")
    a = ap.parse_args(argv)
    if len(a.roots) < 2:
        ap.error("pool needs two results folders or more")
    try:
        for name, counts in pool(a.roots, a.out):
            print(f"{name}: seeds per point {counts}")
    except PoolError as e:
        print(f"pool: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
