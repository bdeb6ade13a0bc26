"""Reduced runs and study files (docs/data-format.md sections 2 and 3): NetCDF4 through h5netcdf,
written atomically, compressed, byte-reproducible and sealed like a run file (a 512-byte
userblock with the SHA-256 of the rest), and read only after the seal checks out."""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from .checksum import USERBLOCK, seal_result, verify_result
from .errors import ContractError
from .geometry import Geometry

ENGINE = "h5netcdf"
# Global attribute of every study file: the name of its parameter dim, "" for a single-run study.
PARAMETER_DIM_ATTR = "parameter_dim"
# Compression of every numeric variable of at least this many values (gzip, shuffled).
COMPRESSION = {"zlib": True, "complevel": 4, "shuffle": True}
COMPRESS_FROM = 64


def open_dataset(path):
    """A reduced-run or study file, loaded into memory (the file is closed on return), after its
    seal checks out (ChecksumError otherwise)."""
    import xarray as xr

    path = Path(path)
    if not path.exists():
        raise ContractError(f"{path}: missing")
    verify_result(path)
    try:
        return xr.load_dataset(path, engine=ENGINE)
    except (OSError, ValueError) as e:
        raise ContractError(f"{path}: not a readable NetCDF4 file ({e})") from None


def _create_untimed(path):
    """An empty HDF5 file with the seal's userblock whose root group records no times, so that
    writing the same Dataset twice gives the same bytes (h5py's File() always tracks the root
    group's times)."""
    import h5py

    fcpl = h5py.h5p.create(h5py.h5p.FILE_CREATE)
    fcpl.set_obj_track_times(False)
    fcpl.set_userblock(USERBLOCK)
    h5py.h5f.create(os.fsencode(str(path)), h5py.h5f.ACC_TRUNC, fcpl=fcpl).close()


def history_line(command, source):
    """The CF `history` entry: the revision and the command that made the file. No date, so
    that a rerun gives the same bytes (the time is in Snakemake's logs and benchmarks)."""
    return f"shearcell {source}: {command}"


def write_dataset(ds, path, command):
    """Write ds as NetCDF4 at path: atomically (a partial file never has the final name),
    numeric variables compressed, a CF `history` attribute (command, `source` revision)
    appended to any the inputs had, byte-identical for equal content, sealed."""
    import h5py
    import xarray as xr

    path = Path(path)
    # Variables in name order: the bytes must not follow the order a computation happened to
    # build them in (set iteration order changes with the interpreter's hash seed).
    ds = xr.Dataset({k: ds[k].variable for k in sorted(ds.data_vars)},
                    coords={k: ds.coords[k].variable for k in sorted(ds.coords)}, attrs=dict(ds.attrs))
    old = ds.attrs.get("history", "")
    line = history_line(command, ds.attrs.get("source", "unknown"))
    ds.attrs["history"] = f"{old}\n{line}" if old else line
    encoding = {}
    for name, var in ds.variables.items():
        if var.dtype.kind in "fiub" and var.size >= COMPRESS_FROM and var.ndim:
            encoding[name] = dict(COMPRESSION)
    tmp = path.with_name(path.name + ".partial")
    _create_untimed(tmp)
    try:
        ds.to_netcdf(tmp, mode="a", engine=ENGINE, encoding=encoding)
        with h5py.File(tmp, "a") as f:   # what h5netcdf writes into a file it creates itself
            f.attrs["_NCProperties"] = np.bytes_(
                f"version=2,h5netcdf={_version('h5netcdf')},hdf5={h5py.version.hdf5_version},h5py={h5py.__version__}")
        seal_result(tmp)
        verify_result(tmp)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def _version(module):
    try:
        return __import__(module).__version__
    except (ImportError, AttributeError):
        return "unknown"


def parameter_dim(ds, where=None):
    """The parameter dim of a study file, None for a single-run study. Read from the global
    attribute PARAMETER_DIM_ATTR that make_study writes; a study file without it is refused."""
    where = where or ds.attrs.get("study", "dataset")
    if PARAMETER_DIM_ATTR not in ds.attrs:
        raise ContractError(f"{where}: no global attribute {PARAMETER_DIM_ATTR!r} "
                            "(a study file from before it was written: regenerate it)")
    dim = str(ds.attrs[PARAMETER_DIM_ATTR])
    if not dim:
        return None
    if dim not in ds.dims:
        raise ContractError(f"{where}: {PARAMETER_DIM_ATTR} = {dim!r} is not a dim of the file {sorted(ds.dims)}")
    return dim


def run_configs(ds, where=None):
    """The resolved kernel configs of a reduced-run or study file: one for a single run, one
    per parameter value for a multi-run study (the `config` variable along its dim)."""
    where = where or ds.attrs.get("study", "dataset")
    try:
        if "config" in ds.attrs:
            return [json.loads(ds.attrs["config"])]
        if "config" in ds:
            return [json.loads(str(t)) for t in np.ravel(ds["config"].values)]
    except json.JSONDecodeError as e:
        raise ContractError(f"{where}: `config` is not JSON ({e})") from None
    raise ContractError(f"{where}: neither a global attribute nor a variable `config`")


def config_of(ds, where=None):
    """The resolved kernel config of a single-run file, or of the first run of a study."""
    return run_configs(ds, where)[0]


def walls_of(ds, where=None):
    """/walls of the run (radius, omega, bumps) from the `walls` attribute, else the config."""
    if "walls" in ds.attrs:
        return json.loads(ds.attrs["walls"])
    return config_of(ds, where)["walls"]


def geometry_of(ds, where=None):
    return Geometry.from_config(config_of(ds, where), where or ds.attrs.get("study", "dataset"))


def tail_decay_rate(da, where="force_pdf"):
    """(k, err) of p(f/<f>) ~ exp(-k f/<f>) from force_pdf's attrs. The file stores
    `tail_exponent` = -k, negative (the paper's sign, docs/data-format.md section 2); a
    positive or missing one breaks the contract and is refused, never folded with abs()."""
    if "tail_exponent" not in da.attrs:
        raise ContractError(f"{where}: no tail_exponent attribute")
    b = float(da.attrs["tail_exponent"])
    err = float(da.attrs.get("tail_exponent_err", np.nan))
    if not np.isfinite(b):
        raise ContractError(f"{where}: tail_exponent is {b} (too few tail samples)")
    if b >= 0:
        raise ContractError(f"{where}: tail_exponent = {b} is not negative; the contract stores "
                            "p(x) ~ exp(tail_exponent x) with tail_exponent < 0")
    if not (err >= 0):
        raise ContractError(f"{where}: tail_exponent_err = {err} is not a non-negative number")
    return -b, err
