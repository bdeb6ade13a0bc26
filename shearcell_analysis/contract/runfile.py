"""The kernel's run file (docs/data-format.md section 1) into numpy arrays: `read_run` (every
element, times relative to the start of shear), `read_parameters`, `read_velocities`. Every
reader checks the file's seal first."""
from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np

from .checksum import verify_result
from .errors import ContractError
from .geometry import Geometry
from .names import (ANGULAR_VELOCITY, ATTR_ONLY_SHEAR_START, CONTACT_FIELDS, CONTACTS, DISKS, OBSERVABLES, PARAMETERS,
                    PARTNER_KINDS, PARTNER_KINDS_ATTR, PHASE_END, PHASE_NAMES, PHASE_START, PHASES, POSITION, RADIUS,
                    SCENE_POSITIONS, SHEAR, PHASE_MEASURED, SPECIES, TIME_SERIES, VELOCITY, WALLS, partner_kinds)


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


@dataclass(frozen=True)
class Phase:
    """One phase of the scene's schedule (/scene/phases/<name>): simulated times in s."""
    name: str
    start: float
    end: float


def _read_phases(f, path, config):
    """The phases of /scene/phases in time order. A file whose /scene/phases holds attributes
    only (compression_start, compression_end, relaxation_end: the couette scene's) gives
    compression, relaxation and shear, the shear ending protocol.shear_time after its start."""
    if PHASES not in f:
        raise ContractError(f"{path}: no /{PHASES} (docs/data-format.md section 1)")
    g = f[PHASES]
    if PHASE_NAMES not in g.attrs:
        a = _attrs(g)
        if ATTR_ONLY_SHEAR_START not in a:
            raise ContractError(f"{path}: /{PHASES} has neither @{PHASE_NAMES} nor @{ATTR_ONLY_SHEAR_START}")
        c0, c1, s0 = (float(a.get("compression_start", 0.0)), float(a.get("compression_end", a[ATTR_ONLY_SHEAR_START])),
                      float(a[ATTR_ONLY_SHEAR_START]))
        s1 = s0 + float(config.get("protocol", {}).get("shear_time", float("nan")))
        return (Phase("compression", c0, c1), Phase("relaxation", c1, s0), Phase(SHEAR, s0, s1))
    phases = []
    for raw in np.atleast_1d(g.attrs[PHASE_NAMES]):
        name = raw.decode() if isinstance(raw, bytes) else str(raw)
        if name not in g:
            raise ContractError(f"{path}: /{PHASES}@{PHASE_NAMES} names {name!r}, but /{PHASES}/{name} is missing")
        a = _attrs(g[name])
        for key in (PHASE_START, PHASE_END):
            if key not in a:
                raise ContractError(f"{path}: /{PHASES}/{name} has no @{key}")
        phases.append(Phase(name, float(a[PHASE_START]), float(a[PHASE_END])))
    return tuple(phases)


def _measured_name(f):
    """The phase /scene/phases@measured names; SHEAR in files written before scenes named it."""
    raw = f[PHASES].attrs.get(PHASE_MEASURED, SHEAR)
    return raw.decode() if isinstance(raw, bytes) else str(raw)


def _phase(phases, name, path):
    for p in phases:
        if p.name == name:
            return p
    raise ContractError(f"{path}: /{PHASES} has no phase {name!r} (its phases: {[p.name for p in phases]})")


@dataclass
class Run:
    time: np.ndarray            # [T] s after the start of the measured phase (shear)
    position: np.ndarray        # [T, N, 2] m
    velocity: np.ndarray        # [T, N, 2] m s-1
    omega: np.ndarray           # [T, N] s-1, counter-clockwise positive
    radius: np.ndarray          # [N]
    species: np.ndarray         # [N]
    config: dict                # the resolved config (/parameters@config): every key filled in
    derived: dict
    walls: dict                 # {"inner": {attrs}, "outer": {attrs}}
    measured_start: float       # s, simulated time: where the measured phase starts (time's 0)
    creator_version: str = "unknown"
    contacts: Contacts = None
    phases: tuple = ()                              # the scene's Phase list, in time order
    measured: str = SHEAR                           # the name of the measured phase
    scene: dict = field(default_factory=dict)       # initial/compressed positions [N, 2]
    observables: dict = field(default_factory=dict)  # name -> (time [S], value [S], unit)
    path: str = ""

    def phase(self, name):
        """The Phase named `name` (ContractError naming the file's phases when there is none)."""
        return _phase(self.phases, name, self.path)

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
    params = _need(f, PARAMETERS, path).attrs
    if "config" not in params:
        raise ContractError(f"{path}: no /{PARAMETERS}@config")
    config = json.loads(_attr_text(params["config"]))
    phases = _read_phases(f, path, config)
    measured = _measured_name(f)
    measured_start = _phase(phases, measured, path).start
    derived = json.loads(_attr_text(params["derived"])) if "derived" in params else {}
    walls = {}
    for name in WALLS:
        g = _need(f, f"walls/{name}", path)
        walls[name] = _attrs(g)
        if "bump_angle0" in g:
            walls[name]["bump_angle0"] = g["bump_angle0"][()]
    creator = _attrs(f["h5md/creator"]) if "h5md/creator" in f else {}
    run = Run(
        time=disks[f"{POSITION}/time"][()] - measured_start,
        position=load(disks[f"{POSITION}/value"]),
        velocity=load(disks[f"{VELOCITY}/value"]),
        omega=load(disks[f"{ANGULAR_VELOCITY}/value"]),
        radius=_need(f, f"{DISKS}/{RADIUS}", path)[()],
        species=_need(f, f"{DISKS}/{SPECIES}", path)[()],
        config=config, derived=derived, walls=walls, measured_start=measured_start, phases=phases, measured=measured,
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
    if OBSERVABLES in f:
        for name, g in f[OBSERVABLES].items():
            unit = _attrs(g).get("unit", _attrs(g["value"]).get("unit", "1"))
            run.observables[name] = (g["time"][()] - measured_start, g["value"][()], str(unit))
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
