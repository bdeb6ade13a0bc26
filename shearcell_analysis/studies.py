"""Gather the reduced runs of one study into results/studies/<study>.nc (data-format section 3)."""
import json

import numpy as np
import xarray as xr

from .contract import PARAMETER_DIM_ATTR, open_dataset
from .provenance import git_revision

# Per-run dims: disks, contacts, data-driven bins differ between the runs of a study, so a
# multi-run study keeps only the variables on the shared grids.
SHARED_DIMS = {"r", "r_phi", "block", "ring", "angle", "nv", "r_pdf", "obs_time"}


def make_study(paths, description):
    """description: {name, figures, description, parameter (dict or None), values, run_ids}."""
    par = description["parameter"]
    runs = [open_dataset(p) for p in paths]
    if not par:
        ds = runs[0].copy()
    else:
        keep = [ds[[v for v in ds.data_vars if set(ds[v].dims) <= SHARED_DIMS]] for ds in runs]
        keep = [k.drop_dims([d for d in ("obs_time",) if d in k.dims]) for k in keep]
        # the phi study's dim is named phi, like the phi(r) profile: the profile becomes phi_r
        keep = [k.rename({par["name"]: f"{par['name']}_r"}) if par["name"] in k else k for k in keep]
        ds = xr.concat(keep, dim=par["name"], data_vars="all", coords="minimal",
                       compat="override", combine_attrs="drop_conflicts")
        ds.coords[par["name"]] = xr.Variable(par["name"], np.asarray(description["values"], float),
                                             {"units": par["units"], "long_name": par["long_name"]})
        ds["run_id"] = xr.Variable(par["name"], np.asarray(description["run_ids"], dtype=object),
                                   {"units": "1", "long_name": "run id (hash of the kernel config)"})
        ds["config"] = xr.Variable(par["name"], np.asarray([r.attrs["config"] for r in runs], dtype=object),
                                   {"units": "1", "long_name": "resolved kernel config (JSON)"})
        for name in ("run_id", "config"):
            ds.attrs.pop(name, None)
    ds.attrs.update({
        "title": f"shearcell study {description['name']}",
        "study": description["name"],
        "figures": json.dumps(description["figures"]),
        "study_description": description["description"],
        "run_ids": json.dumps(description["run_ids"]),
        "source": git_revision(),
        PARAMETER_DIM_ATTR: par["name"] if par else "",
    })
    return ds
