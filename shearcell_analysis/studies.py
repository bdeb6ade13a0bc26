"""Gather the reduced runs of one study into results/studies/<study>.nc (data-format section 3).

A study point is an ensemble of seeds: its runs are first combined (ensemble.combine_point: mean
over seeds, standard errors with the seed spread, each seed's values along dim `seed`), then the
points are concatenated along the study's parameter.
"""
import json

import numpy as np
import xarray as xr

from .contract import PARAMETER_DIM_ATTR, open_dataset
from .ensemble import combine_point
from .provenance import git_revision

# Per-run dims: disks, contacts, the snapshot and the observables differ between the runs of a
# study, so a multi-point study keeps only the variables on the shared grids (the pdf bins are
# put on one grid per point, not across points, so they stay out too).
SHARED_DIMS = {"r", "r_phi", "block", "ring", "angle", "nv", "r_pdf", "f_bin", "seed"}


def point_groups(paths, description):
    """The reduced files of each point: description["run_ids"] is per point a list of run ids
    (one per seed) or, for one seed per point, a run id."""
    ids = description["run_ids"]
    groups, k = [], 0
    for entry in ids:
        n = len(entry) if isinstance(entry, list) else 1
        groups.append(list(paths[k:k + n]))
        k += n
    if k != len(paths):
        raise ValueError(f"{description['name']}: {len(paths)} reduced files for {k} runs")
    return groups


def make_study(paths, description):
    """description: {name, figures, description, parameter (dict or None), values, run_ids,
    seeds (optional: the kernel seed of each run, grouped like run_ids)}."""
    par = description["parameter"]
    groups = point_groups(list(paths), description)
    ids = [e if isinstance(e, list) else [e] for e in description["run_ids"]]
    seeds = description.get("seeds") or [None] * len(groups)
    points = []
    for files, rid, sd in zip(groups, ids, seeds):
        runs = [open_dataset(p) for p in files]
        points.append(combine_point(runs, kernel_seeds=sd, run_ids=rid))
    if not par:
        ds = points[0]
    else:
        keep = [p[[v for v in p.data_vars if set(p[v].dims) <= SHARED_DIMS and v != "seed_run_id"]]
                for p in points]
        # the phi study's dim is named phi, like the phi(r) profile: the profile becomes phi_r
        # (and its companions phi_err, phi_by_seed become phi_r_err, phi_r_by_seed)
        name = par["name"]
        keep = [k.rename({v: f"{name}_r{v[len(name):]}" for v in (name, f"{name}_err", f"{name}_by_seed")
                          if v in k}) for k in keep]
        ds = xr.concat(keep, dim=name, data_vars="all", coords="minimal", join="outer",
                       compat="override", combine_attrs="drop_conflicts", fill_value=np.nan)
        ds.coords[name] = xr.Variable(name, np.asarray(description["values"], float),
                                      {"units": par["units"], "long_name": par["long_name"]})
        ds["seed_count"] = ds["seed_count"].astype(np.int64)
        ds["kernel_seed"] = ds["kernel_seed"].fillna(-1).astype(np.int64)
        ds["run_id"] = xr.Variable((name, "seed"), np.asarray(
            [r + [""] * (ds.sizes["seed"] - len(r)) for r in ids], dtype=object),
            {"units": "1", "long_name": "run id (hash of the kernel config) of each seed"})
        ds["config"] = xr.Variable(name, np.asarray([p.attrs["config"] for p in points], dtype=object),
                                   {"units": "1", "long_name": "resolved kernel config of the first seed (JSON)"})
        for attr in ("run_id", "config", "seed_count", "kernel_seeds"):
            ds.attrs.pop(attr, None)
    ds.attrs.update({
        "title": f"shearcell study {description['name']}",
        "study": description["name"],
        "figures": json.dumps(description["figures"]),
        "study_description": description["description"],
        "run_ids": json.dumps(description["run_ids"]),
        "seeds_per_point": json.dumps([len(g) for g in groups]),
        "source": git_revision(),
        PARAMETER_DIM_ATTR: par["name"] if par else "",
    })
    return ds
