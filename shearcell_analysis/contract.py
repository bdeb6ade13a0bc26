"""The data contract of docs/data-format.md, in one place: the one reader (and writer) of its files.

Everything that opens a kernel result (`run.h5`, section 1) or a reduced/study NetCDF file
(sections 2 and 3) goes through this module: the reductions, the figures (figures/_common.py),
the paper checks (paper_checks/results.py) and the test writers (tests/synthetic*.py). A file
that breaks the contract raises ContractError, whose message names the file and the element.

What lives here:
- the H5MD element names and the contact partner kinds (read from the file's
  `/contacts@partner_kinds`, never as bare integers);
- the result checksum: a 512-byte userblock holding the SHA-256 of every byte after it
  (`verify_result`, `seal_result`); the kernel's `shearcell verify FILE` checks the same;
- `read_run`: a run file into numpy arrays, times relative to the start of shear;
- the NetCDF side: `open_dataset`, `write_dataset` (atomic, compressed, CF `history`,
  byte-reproducible), the study parameter dim (`parameter_dim`, from the global attribute
  PARAMETER_DIM_ATTR, never guessed from the study name), the run configs of a study file;
- the sign conventions the files store (the force tail exponent is negative);
- the geometry the normalisation uses (`Geometry`).
"""
from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


class ContractError(ValueError):
    """A file that does not follow docs/data-format.md; the message names the file and why."""


class ChecksumError(ContractError):
    """A result file whose bytes do not match the checksum in its userblock (or that has none)."""


# ---------------------------------------------------------------------------------------------
# Section 1: the kernel's run file
# ---------------------------------------------------------------------------------------------

DISKS = "particles/disks"
POSITION, VELOCITY, ANGULAR_VELOCITY = "position", "velocity", "angular_velocity"
TIME_SERIES = (POSITION, VELOCITY, ANGULAR_VELOCITY)        # each /step, /time, /value
RADIUS, SPECIES, MASS = "radius", "species", "mass"         # time-independent elements
OBSERVABLES = "observables"
CONTACTS = "contacts"
CONTACT_FIELDS = ("step", "time", "offset", "i", "partner_kind", "j", "normal", "fn", "ft")
WALLS = ("inner", "outer")
SCENE_POSITIONS = ("initial_position", "compressed_position")
PHASES = "scene/phases"
SHEAR_START = "relaxation_end"          # attribute of PHASES: the start of shear (s)
PARAMETERS = "parameters"               # attrs: config (resolved, JSON), derived (JSON)

# COORDINATION.md contract 1: /contacts@partner_kinds, index = the int8 value of partner_kind.
PARTNER_KINDS = ("disk", "inner_wall", "outer_wall", "inner_bump", "outer_bump")
PARTNER_KINDS_ATTR = "partner_kinds"
# The spelling of files written before the kernel took the contract's names (commit 6f4f2ee
# and older: "inner ring", ...). Read, never written.
_LEGACY_KINDS = {"inner ring": "inner_wall", "outer ring": "outer_wall",
                 "inner bump": "inner_bump", "outer bump": "outer_bump"}

# Result integrity (docs/data-format.md section 1, "Checksum"): the file's first 512 bytes are
# an HDF5 userblock holding this header, then zeros; the digest covers every byte after it.
USERBLOCK = 512
CHECKSUM_HEADER = "shearcell-result 1\n"
HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"
# Until the kernel seals every result (docs/data-format.md section 1), a file without the
# userblock is read with a warning on stderr instead of being refused; False refuses it too.
ALLOW_UNSEALED = True
_UNSEALED = "no checksum"


def _header(digest_hex, nbytes):
    text = f"{CHECKSUM_HEADER}sha256 {digest_hex}\nbytes {nbytes}\n".encode("ascii")
    return text + b"\0" * (USERBLOCK - len(text))


def _digest_after_userblock(path):
    h = hashlib.sha256()
    n = 0
    with open(path, "rb") as fh:
        fh.seek(USERBLOCK)
        while True:
            chunk = fh.read(1 << 22)
            if not chunk:
                break
            h.update(chunk)
            n += len(chunk)
    return h.hexdigest(), n


def checksum_problem(path):
    """None when path is a complete, undamaged result file; else the reason, in words."""
    path = Path(path)
    try:
        size = path.stat().st_size
        with open(path, "rb") as fh:
            head = fh.read(USERBLOCK + len(HDF5_SIGNATURE))
    except OSError as e:
        return f"cannot read it: {e.strerror or e}"
    if size < USERBLOCK:
        return f"truncated: {size} bytes, shorter than the {USERBLOCK}-byte checksum header"
    if head.startswith(HDF5_SIGNATURE):
        return _UNSEALED + " (an HDF5 file without the shearcell userblock: written by a kernel before the checksum)"
    text = head[:USERBLOCK]
    try:
        lines = text.rstrip(b"\0").decode("ascii").split("\n")
        assert lines[0] + "\n" == CHECKSUM_HEADER and lines[1].startswith("sha256 ") and lines[2].startswith("bytes ")
        stated, nbytes = lines[1][7:], int(lines[2][6:])
        assert len(stated) == 64 and all(c in "0123456789abcdef" for c in stated)
        assert text == _header(stated, nbytes)
    except (UnicodeDecodeError, AssertionError, IndexError, ValueError):
        return f"no valid shearcell checksum header in its first {USERBLOCK} bytes (damaged, or not a shearcell result)"
    if size - USERBLOCK != nbytes:
        return f"{size - USERBLOCK} bytes after the header, the checksum covers {nbytes} (truncated or extended)"
    actual, _ = _digest_after_userblock(path)
    if actual != stated:
        return f"SHA-256 mismatch: the header says {stated[:16]}..., the bytes give {actual[:16]}... (damaged)"
    return None


def verify_result(path, allow_unsealed=None):
    """Raise ChecksumError (naming the file) unless path is an undamaged result file."""
    problem = checksum_problem(path)
    if problem and problem.startswith(_UNSEALED) and (ALLOW_UNSEALED if allow_unsealed is None else allow_unsealed):
        import sys
        print(f"shearcell contract: warning: {path}: {problem}", file=sys.stderr)
        return
    if problem:
        raise ChecksumError(f"{path}: {problem}")


def seal_result(path):
    """Write the checksum header into the userblock of an HDF5 file created with
    userblock_size=USERBLOCK (h5py: File(path, "w", userblock_size=contract.USERBLOCK)).
    For test writers; the kernel seals its own files."""
    with open(path, "rb") as fh:
        fh.seek(USERBLOCK)
        if fh.read(len(HDF5_SIGNATURE)) != HDF5_SIGNATURE:
            raise ContractError(f"{path}: not an HDF5 file with a {USERBLOCK}-byte userblock")
    digest, n = _digest_after_userblock(path)
    with open(path, "r+b") as fh:
        fh.write(_header(digest, n))


def _attr_text(value):
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray) and value.dtype.kind in "SO":
        return _attr_text(value.flat[0])
    return str(value)


def _attrs(obj):
    out = {}
    for k, v in obj.attrs.items():
        if isinstance(v, np.ndarray) and v.size == 1:
            v = v.item()
        if isinstance(v, (bytes, np.bytes_)):
            v = v.decode()
        if isinstance(v, np.generic):
            v = v.item()
        out[k] = v
    return out


def partner_kinds(names, where="file"):
    """The contract's names for the stored /contacts@partner_kinds (index = int8 value)."""
    out = []
    for raw in names:
        name = raw.decode() if isinstance(raw, bytes) else str(raw)
        name = _LEGACY_KINDS.get(name, name)
        if name not in PARTNER_KINDS:
            raise ContractError(f"{where}: /contacts@{PARTNER_KINDS_ATTR} holds {name!r}, "
                                f"not one of {list(PARTNER_KINDS)}")
        out.append(name)
    if len(set(out)) != len(out):
        raise ContractError(f"{where}: /contacts@{PARTNER_KINDS_ATTR} repeats a name: {out}")
    return tuple(out)


@dataclass
class Contacts:
    offset: np.ndarray      # [T+1]
    i: np.ndarray           # [M]
    kind: np.ndarray        # [M] int8, index into kinds
    j: np.ndarray           # [M]
    normal: np.ndarray      # [M, 2], from disk i towards the partner
    fn: np.ndarray          # [M]
    ft: np.ndarray          # [M], along t = (-n_y, n_x)
    kinds: tuple = PARTNER_KINDS   # the file's partner_kinds, in the contract's names

    def snapshot(self, k):
        """Slice of the contacts of snapshot k."""
        return slice(int(self.offset[k]), int(self.offset[k + 1]))

    def code(self, name):
        """The int8 value the file stores for partner kind `name` (None if the file has none)."""
        if name not in PARTNER_KINDS:
            raise ValueError(f"{name!r} is not a partner kind of the contract {list(PARTNER_KINDS)}")
        return self.kinds.index(name) if name in self.kinds else None

    def is_kind(self, name, sl=slice(None)):
        """Boolean mask of the contacts (of slice sl) whose partner is of kind `name`."""
        code = self.code(name)
        kind = self.kind[sl]
        return np.zeros(kind.shape, bool) if code is None else kind == code


@dataclass
class Run:
    time: np.ndarray            # [T] s after the start of shear
    position: np.ndarray        # [T, N, 2] m
    velocity: np.ndarray        # [T, N, 2] m s-1
    omega: np.ndarray           # [T, N] s-1, counter-clockwise positive
    radius: np.ndarray          # [N]
    species: np.ndarray         # [N]
    config: dict                # the resolved config (/parameters@config): every key filled in
    derived: dict
    walls: dict                 # {"inner": {attrs}, "outer": {attrs}}
    shear_start: float
    creator_version: str = "unknown"
    contacts: Contacts = None
    scene: dict = field(default_factory=dict)       # initial/compressed positions [N, 2], phases
    observables: dict = field(default_factory=dict)  # name -> (time [S], value [S], unit)
    path: str = ""

    @property
    def geometry(self):
        return Geometry.from_run(self)

    @property
    def r_in(self):
        return self.geometry.r_in

    @property
    def r_out(self):
        return self.geometry.r_out

    @property
    def d_small(self):
        return self.geometry.d_small

    @property
    def drive(self):
        """(ring name, signed wall speed omega R) of the ring that drives the shear."""
        return self.geometry.drive


def _need(f, name, path):
    if name not in f:
        raise ContractError(f"{path}: no /{name} (docs/data-format.md section 1)")
    return f[name]


def read_run(path, verify=True):
    """The run file at path as a Run. verify: check the checksum first (ChecksumError)."""
    import h5py

    path = str(path)
    if verify:
        verify_result(path)
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise ContractError(f"{path}: not a readable HDF5 file ({e})") from None
    with f:
        try:
            return _read_run(f, path)
        except (KeyError, ValueError, TypeError, OSError) as e:
            if isinstance(e, ContractError):
                raise
            raise ContractError(f"{path}: {type(e).__name__}: {e}") from None


def _read_run(f, path, lazy=False):
    """lazy: the time series and the contact arrays stay h5py datasets (RunFrames reads them
    one snapshot at a time); else everything is read into numpy arrays."""
    load = (lambda d: d) if lazy else (lambda d: d[()])
    disks = _need(f, DISKS, path)
    for name in TIME_SERIES:
        for part in ("step", "time", "value"):
            _need(f, f"{DISKS}/{name}/{part}", path)
    phases = _attrs(f[PHASES]) if PHASES in f else {}
    shear_start = float(phases.get(SHEAR_START, 0.0))
    params = _need(f, PARAMETERS, path).attrs
    if "config" not in params:
        raise ContractError(f"{path}: no /{PARAMETERS}@config")
    config = json.loads(_attr_text(params["config"]))
    derived = json.loads(_attr_text(params["derived"])) if "derived" in params else {}
    walls = {}
    for name in WALLS:
        g = _need(f, f"walls/{name}", path)
        walls[name] = _attrs(g)
        if "bump_angle0" in g:
            walls[name]["bump_angle0"] = g["bump_angle0"][()]
    creator = _attrs(f["h5md/creator"]) if "h5md/creator" in f else {}
    run = Run(
        time=disks[f"{POSITION}/time"][()] - shear_start,
        position=load(disks[f"{POSITION}/value"]),
        velocity=load(disks[f"{VELOCITY}/value"]),
        omega=load(disks[f"{ANGULAR_VELOCITY}/value"]),
        radius=_need(f, f"{DISKS}/{RADIUS}", path)[()],
        species=_need(f, f"{DISKS}/{SPECIES}", path)[()],
        config=config, derived=derived, walls=walls, shear_start=shear_start,
        creator_version=str(creator.get("version", "unknown")), path=path,
    )
    T, N = run.time.size, run.radius.size
    for name, arr, shape in ((POSITION, run.position, (T, N, 2)), (VELOCITY, run.velocity, (T, N, 2)),
                             (ANGULAR_VELOCITY, run.omega, (T, N))):
        if arr.shape != shape:
            raise ContractError(f"{path}: /{DISKS}/{name}/value has shape {arr.shape}, expected {shape}")
    if CONTACTS in f:
        c = f[CONTACTS]
        for name in CONTACT_FIELDS:
            _need(f, f"{CONTACTS}/{name}", path)
        if PARTNER_KINDS_ATTR not in c.attrs:
            raise ContractError(f"{path}: /{CONTACTS} has no {PARTNER_KINDS_ATTR} attribute")
        f64 = (lambda d: d) if lazy else (lambda d: d[()].astype(np.float64))
        run.contacts = Contacts(
            offset=c["offset"][()], i=load(c["i"]), kind=load(c["partner_kind"]), j=load(c["j"]),
            normal=f64(c["normal"]), fn=f64(c["fn"]), ft=f64(c["ft"]),
            kinds=partner_kinds(c.attrs[PARTNER_KINDS_ATTR], path),
        )
        M = run.contacts.i.size
        if run.contacts.offset.shape != (T + 1,) or (T and run.contacts.offset[-1] != M):
            raise ContractError(f"{path}: /{CONTACTS}/offset does not index {M} contacts in {T} snapshots")
        if M and not lazy and (run.contacts.kind.min() < 0 or run.contacts.kind.max() >= len(run.contacts.kinds)):
            raise ContractError(f"{path}: /{CONTACTS}/partner_kind outside 0..{len(run.contacts.kinds) - 1}")
    for key in SCENE_POSITIONS:
        if f"scene/{key}" in f:
            run.scene[key] = f[f"scene/{key}"][()]
    run.scene["phases"] = phases
    if OBSERVABLES in f:
        for name, g in f[OBSERVABLES].items():
            unit = _attrs(g).get("unit", _attrs(g["value"]).get("unit", "1"))
            run.observables[name] = (g["time"][()] - shear_start, g["value"][()], str(unit))
    return run


def read_parameters(path, verify=True):
    """(config, derived) of a run file: /parameters@config (resolved, every default filled in)
    and /parameters@derived, without reading the snapshots."""
    import h5py

    path = str(path)
    if verify:
        verify_result(path)
    try:
        with h5py.File(path, "r") as f:
            attrs = _need(f, PARAMETERS, path).attrs
            config = json.loads(_attr_text(attrs["config"]))
            derived = json.loads(_attr_text(attrs["derived"])) if "derived" in attrs else {}
    except (OSError, KeyError, json.JSONDecodeError) as e:
        raise ContractError(f"{path}: {type(e).__name__}: {e}") from None
    return config, derived


def read_velocities(path, verify=True):
    """(t [T] s from the first snapshot, velocity [T, N, 2], resolved config) of a run file:
    the few elements a particles-scene check needs, without the couette geometry."""
    import h5py

    path = str(path)
    if verify:
        verify_result(path)
    try:
        with h5py.File(path, "r") as f:
            grp = _need(f, f"{DISKS}/{VELOCITY}", path)
            t = np.asarray(grp["time"][...], float)
            v = np.asarray(grp["value"][...], float)
            config = json.loads(_attr_text(_need(f, PARAMETERS, path).attrs["config"]))
    except (OSError, KeyError) as e:
        raise ContractError(f"{path}: {type(e).__name__}: {e}") from None
    return t - (t[0] if t.size else 0.0), v, config


@dataclass
class Snapshot:
    """One position snapshot of a run file (RunFrames.snapshot)."""
    index: int
    time: float                 # s after the start of shear
    position: np.ndarray        # [N, 2] m
    velocity: np.ndarray        # [N, 2] m s-1
    omega: np.ndarray           # [N] s-1
    contacts: Contacts = None   # this snapshot's contacts alone (offset [0, M]), or None


class RunFrames:
    """A run file opened to be read one snapshot at a time, for what must not hold every
    snapshot in memory (the movies, the XDMF sidecars):

        with contract.RunFrames(path) as frames:
            frames.run          # a Run whose time series (and contact arrays) are unread datasets
            frames.snapshot(k)  # Snapshot k as numpy arrays
            frames.datasets()   # H5MD path, shape and dtype of each snapshot element
            frames.stored_time  # the snapshot times as the file stores them

    verify: check the checksum first (ChecksumError), as read_run does."""

    def __init__(self, path, verify=True):
        import h5py

        self.path = str(path)
        if verify:
            verify_result(self.path)
        try:
            self._f = h5py.File(self.path, "r")
        except OSError as e:
            raise ContractError(f"{self.path}: not a readable HDF5 file ({e})") from None
        try:
            self.run = _read_run(self._f, self.path, lazy=True)
        except (KeyError, ValueError, TypeError, OSError) as e:
            self._f.close()
            if isinstance(e, ContractError):
                raise
            raise ContractError(f"{self.path}: {type(e).__name__}: {e}") from None
        # the snapshot times as stored (s since the start of the simulation), bit for bit
        self.stored_time = self._f[f"{DISKS}/{POSITION}/time"][()]
        c = self.run.contacts
        self._contact_time = None
        if c is not None:
            self._contact_time = self._f[f"{CONTACTS}/time"][()] - self.run.shear_start

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        self._f.close()

    def __len__(self):
        return int(self.run.time.size)

    def snapshot(self, k):
        run = self.run
        t = float(run.time[k])
        snap = Snapshot(k, t, run.position[k], run.velocity[k], run.omega[k])
        c = run.contacts
        if c is not None:
            # /contacts has one entry per position snapshot (section 1); matched by time
            kc = int(np.argmin(np.abs(self._contact_time - t)))
            if abs(self._contact_time[kc] - t) <= 1e-9 * max(1.0, abs(t)):
                a, b = int(c.offset[kc]), int(c.offset[kc + 1])
                kind = c.kind[a:b]
                if kind.size and (kind.min() < 0 or kind.max() >= len(c.kinds)):
                    raise ContractError(f"{self.path}: /{CONTACTS}/partner_kind outside 0..{len(c.kinds) - 1}")
                snap.contacts = Contacts(
                    offset=np.array([0, b - a]), i=c.i[a:b], kind=kind, j=c.j[a:b],
                    normal=c.normal[a:b].astype(np.float64), fn=c.fn[a:b].astype(np.float64),
                    ft=c.ft[a:b].astype(np.float64), kinds=c.kinds)
        return snap

    def datasets(self):
        """{element: (H5MD path, shape, dtype)} of the snapshot series and the per-disk constants."""
        out = {}
        for name in TIME_SERIES:
            d = self._f[f"{DISKS}/{name}/value"]
            out[name] = (f"/{DISKS}/{name}/value", tuple(d.shape), np.dtype(d.dtype))
        for name in (RADIUS, SPECIES, MASS):
            if f"{DISKS}/{name}" in self._f:
                d = self._f[f"{DISKS}/{name}"]
                out[name] = (f"/{DISKS}/{name}", tuple(d.shape), np.dtype(d.dtype))
        out["time"] = (f"/{DISKS}/{POSITION}/time", (len(self),), np.dtype(np.float64))
        return out


# ---------------------------------------------------------------------------------------------
# The geometry of a run: lengths and speeds the normalisation uses (section 2)
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Geometry:
    d_small: float      # diameter of species 0 (m)
    r_in: float         # inner ring radius (m)
    r_out: float        # outer ring radius, final (m)
    omega_in: float     # s-1, counter-clockwise positive
    omega_out: float

    @classmethod
    def from_config(cls, config, where="config"):
        """From a resolved kernel config (/parameters@config, or a NetCDF file's `config`)."""
        try:
            walls = config["walls"]
            return cls(float(config["species"][0]["diameter"]), float(walls["inner"]["radius"]),
                       float(walls["outer"]["radius"]), float(walls["inner"].get("omega", 0.0)),
                       float(walls["outer"].get("omega", 0.0)))
        except (KeyError, IndexError, TypeError) as e:
            raise ContractError(f"{where}: the resolved config lacks a geometry key: {e}") from None

    @classmethod
    def from_run(cls, run):
        """The rings as the run file's /walls state them (final radii); d_small from the config."""
        species = run.config.get("species")
        d = float(species[0]["diameter"]) if species else float(2 * run.radius[run.species == 0][0])
        w = run.walls
        return cls(d, float(w["inner"]["radius"]), float(w["outer"]["radius"]),
                   float(w["inner"]["omega"]), float(w["outer"]["omega"]))

    @property
    def drive(self):
        """(ring name, signed wall speed omega R) of the ring that drives the shear: the inner
        one unless it stands still (docs/data-format.md section 2)."""
        if self.omega_in != 0.0:
            return "inner", self.omega_in * self.r_in
        return "outer", self.omega_out * self.r_out

    @property
    def gap(self):
        """Width of the gap in d_small."""
        return (self.r_out - self.r_in) / self.d_small

    def as_dict(self):
        return {"d_small": self.d_small, "r_in": self.r_in, "r_out": self.r_out,
                "omega_in": self.omega_in, "omega_out": self.omega_out}


# ---------------------------------------------------------------------------------------------
# Sections 2 and 3: reduced runs and study files (NetCDF4 via h5netcdf)
# ---------------------------------------------------------------------------------------------

ENGINE = "h5netcdf"
# Global attribute of every study file: the name of its parameter dim, "" for a single-run study.
PARAMETER_DIM_ATTR = "parameter_dim"
# Compression of every numeric variable of at least this many values (gzip, shuffled).
COMPRESSION = {"zlib": True, "complevel": 4, "shuffle": True}
COMPRESS_FROM = 64


def open_dataset(path):
    """A reduced-run or study file, loaded into memory (the file is closed on return)."""
    import xarray as xr

    path = Path(path)
    if not path.exists():
        raise ContractError(f"{path}: missing")
    try:
        return xr.load_dataset(path, engine=ENGINE)
    except (OSError, ValueError) as e:
        raise ContractError(f"{path}: not a readable NetCDF4 file ({e})") from None


def _create_untimed(path):
    """An empty HDF5 file whose root group records no times, so that writing the same
    Dataset twice gives the same bytes (h5py's File() always tracks the root group's times)."""
    import h5py

    fcpl = h5py.h5p.create(h5py.h5p.FILE_CREATE)
    fcpl.set_obj_track_times(False)
    h5py.h5f.create(os.fsencode(str(path)), h5py.h5f.ACC_TRUNC, fcpl=fcpl).close()


def history_line(command, source):
    """The CF `history` entry: the revision and the command that made the file. No date, so
    that a rerun gives the same bytes (the time is in Snakemake's logs and benchmarks)."""
    return f"shearcell {source}: {command}"


def write_dataset(ds, path, command):
    """Write ds as NetCDF4 at path: atomically (a partial file never has the final name),
    numeric variables compressed, a CF `history` attribute (command, `source` revision)
    appended to any the inputs had, byte-identical for equal content."""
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
