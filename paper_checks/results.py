"""Read-only access to results/: the study and reduced NetCDF files of docs/data-format.md.

Everything the checks know about the file layout lives here, so that a change of the contract is
one edit. A missing file, variable or parameter value raises NotComputable with the reason.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import xarray as xr

from .model import NotComputable

# Study name -> parameter dim (None: single-run study), as docs/data-format.md §3 names them.
STUDIES = {
    "base": None, "mu": "mu", "e_n": "e_n", "alpha": "alpha", "mu_bottom": "mu_bottom",
    "reference": None, "phi": "phi", "outer": None, "reversed": None,
}


class Results:
    def __init__(self, root):
        self.root = Path(root)
        self._open = {}

    def path(self, rel) -> Path:
        return self.root / rel

    def study(self, name) -> xr.Dataset:
        return self._dataset(Path("studies") / f"{name}.nc")

    def reduced(self, run_id) -> xr.Dataset:
        return self._dataset(Path("reduced") / f"{run_id}.nc")

    def _dataset(self, rel) -> xr.Dataset:
        if rel not in self._open:
            p = self.root / rel
            if not p.exists():
                raise NotComputable(f"missing input {p}")
            self._open[rel] = xr.load_dataset(p, engine="h5netcdf")
        return self._open[rel]

    def var(self, study, name, select=None) -> xr.DataArray:
        """Variable `name` of a study, with the study parameter chosen by `select`."""
        ds = self.study(study)
        if name not in ds:
            raise NotComputable(f"{study}.nc has no variable {name!r}")
        return pick(ds[name], select, f"{study}.nc")

    def param_values(self, study) -> np.ndarray:
        dim = STUDIES.get(study)
        ds = self.study(study)
        if dim is None or dim not in ds.dims:
            raise NotComputable(f"{study}.nc has no parameter dim {dim!r}")
        return np.asarray(ds[dim].values, float)

    def attrs_json(self, study, key) -> dict:
        """A JSON global attribute (config, derived) of a study, or of its reduced run."""
        ds = self.study(study)
        text = ds.attrs.get(key)
        if text is None and "run_id" in ds.attrs:
            text = self.reduced(ds.attrs["run_id"]).attrs.get(key)
        if text is None:
            raise NotComputable(f"{study}.nc has no global attribute {key!r}")
        return json.loads(text) if isinstance(text, str) else dict(text)


def pick(da, select, where) -> xr.DataArray:
    for dim, value in (select or {}).items():
        if dim not in da.dims:
            raise NotComputable(f"{where}: {da.name} has no dim {dim!r} to select {value}")
        coord = np.asarray(da[dim].values, float)
        hit = np.flatnonzero(np.isclose(coord, float(value), rtol=1e-3, atol=1e-12))
        if hit.size == 0:
            raise NotComputable(f"{where}: {dim} = {value} not among {coord.tolist()}")
        da = da.isel({dim: int(hit[0])})
    return da


def profile_arrays(da, err=None):
    """(r, y, err) as float arrays along the profile's only remaining dim, NaNs kept."""
    if da.ndim != 1:
        raise NotComputable(f"{da.name}: expected one dim after selection, got {da.dims}")
    dim = da.dims[0]
    x = np.asarray(da[dim].values if dim in da.coords else np.arange(da.size), float)
    y = np.asarray(da.values, float)
    e = None if err is None else np.asarray(err.values, float)
    return x, y, e




def geometry(config) -> dict:
    """The lengths the normalisation uses, from a resolved kernel config."""
    try:
        species0 = config["species"][0]
        walls = config["walls"]
        return {
            "d_small": float(species0["diameter"]),
            "r_in": float(walls["inner"]["radius"]),
            "r_out": float(walls["outer"]["radius"]),
            "omega_in": float(walls["inner"].get("omega", 0.0)),
            "omega_out": float(walls["outer"].get("omega", 0.0)),
        }
    except (KeyError, IndexError, TypeError) as e:
        raise NotComputable(f"resolved config lacks a geometry key: {e}") from e
