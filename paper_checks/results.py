"""Read-only access to results/ for the checks: the study and reduced NetCDF files and the
run files of docs/data-format.md, all read through shearcell_analysis.contract (the one reader
of the contract). A missing file, variable or parameter value raises NotComputable with the
reason; a file that breaks the contract raises contract.ContractError (a ValueError, which the
checker reports as NOT COMPUTABLE with its message).
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import xarray as xr

from .values import NotComputable

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from shearcell_analysis import contract  # noqa: E402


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
            self._open[rel] = contract.open_dataset(p)
        return self._open[rel]

    def param_dim(self, study) -> str:
        """The study's parameter dim, as its file states it (NotComputable for a single run)."""
        dim = contract.parameter_dim(self.study(study), f"{study}.nc")
        if dim is None:
            raise NotComputable(f"{study}.nc is a single-run study: no parameter dim")
        return dim

    def var(self, study, name, select=None) -> xr.DataArray:
        """Variable `name` of a study, with the study parameter chosen by `select`."""
        ds = self.study(study)
        if name not in ds:
            raise NotComputable(f"{study}.nc has no variable {name!r}")
        return pick(ds[name], select, f"{study}.nc")

    def param_values(self, study) -> np.ndarray:
        return np.asarray(self.study(study)[self.param_dim(study)].values, float)

    def attrs_json(self, study, key) -> dict:
        """A JSON global attribute (config, derived) of a study, or of its reduced run; for
        `config` of a multi-run study, the first run's resolved config."""
        ds = self.study(study)
        text = ds.attrs.get(key)
        if text is None and "run_id" in ds.attrs:
            text = self.reduced(ds.attrs["run_id"]).attrs.get(key)
        if text is None and key == "config" and "config" in ds:
            return contract.config_of(ds, f"{study}.nc")
        if text is None:
            raise NotComputable(f"{study}.nc has no global attribute {key!r}")
        return json.loads(text) if isinstance(text, str) else dict(text)

    def geometry(self, study) -> dict:
        """The lengths the normalisation uses, from the study's resolved kernel config."""
        return geometry(self.attrs_json(study, "config"))

    def run_file(self, rel, verify=True):
        """(t, velocity, config) of a kernel run file under results/ (contract.read_velocities)."""
        p = self.root / rel
        if not p.exists():
            raise NotComputable(f"missing input {p}")
        return contract.read_velocities(p, verify=verify)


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
    """The lengths the normalisation uses, from a resolved kernel config (contract.Geometry)."""
    try:
        return contract.Geometry.from_config(config).as_dict()
    except contract.ContractError as e:
        raise NotComputable(str(e)) from e
