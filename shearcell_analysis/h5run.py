"""Read a kernel run file (docs/data-format.md section 1) into plain numpy arrays.

The ring centre is taken as the origin of the position frame (the kernel's couette scene).
Times are returned relative to the start of shear (/scene/phases@relaxation_end), because
the config's snapshot schedule and the reduction windows are written that way.
"""
import json
from dataclasses import dataclass, field

import h5py
import numpy as np

CONTACT_KINDS = {"disk": 0, "inner_ring": 1, "outer_ring": 2, "inner_bump": 3, "outer_bump": 4}


@dataclass
class Contacts:
    offset: np.ndarray      # [T+1]
    i: np.ndarray           # [M]
    kind: np.ndarray        # [M]
    j: np.ndarray           # [M]
    normal: np.ndarray      # [M, 2], from disk i towards the partner
    fn: np.ndarray          # [M]
    ft: np.ndarray          # [M], along t = (-n_y, n_x)

    def snapshot(self, k):
        """Slice of the contacts of snapshot k."""
        return slice(int(self.offset[k]), int(self.offset[k + 1]))


@dataclass
class Run:
    time: np.ndarray            # [T] s after the start of shear
    position: np.ndarray        # [T, N, 2] m
    velocity: np.ndarray        # [T, N, 2] m s-1
    omega: np.ndarray           # [T, N] s-1, counter-clockwise positive
    radius: np.ndarray          # [N]
    species: np.ndarray         # [N]
    config: dict
    derived: dict
    walls: dict                 # {"inner": {attrs}, "outer": {attrs}}
    shear_start: float
    creator_version: str = "unknown"
    contacts: Contacts = None
    scene: dict = field(default_factory=dict)       # initial/compressed positions [N, 2]
    observables: dict = field(default_factory=dict)  # name -> (time [S], value [S], unit)

    @property
    def r_in(self):
        return float(self.walls["inner"]["radius"])

    @property
    def r_out(self):
        return float(self.walls["outer"]["radius"])

    @property
    def d_small(self):
        species = self.config.get("species")
        if species:
            return float(species[0]["diameter"])
        return float(2 * self.radius[self.species == 0][0])

    @property
    def drive(self):
        """(ring name, signed wall speed omega R) of the ring that drives the shear."""
        w_in = float(self.walls["inner"]["omega"])
        if w_in != 0.0:
            return "inner", w_in * self.r_in
        return "outer", float(self.walls["outer"]["omega"]) * self.r_out


def _attr_text(value):
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray) and value.dtype.kind in "SO":
        return _attr_text(value.flat[0])
    return str(value)


def _attrs(group):
    out = {}
    for k, v in group.attrs.items():
        if isinstance(v, np.ndarray) and v.size == 1:
            v = v.item()
        if isinstance(v, (bytes, np.bytes_)):
            v = v.decode()
        if isinstance(v, np.generic):
            v = v.item()
        out[k] = v
    return out


def read_run(path):
    with h5py.File(path, "r") as f:
        disks = f["particles/disks"]
        phases = _attrs(f["scene/phases"]) if "scene/phases" in f else {}
        shear_start = float(phases.get("relaxation_end", 0.0))
        time = disks["position/time"][()] - shear_start
        params = f["parameters"].attrs
        config = json.loads(_attr_text(params["config"]))
        derived = json.loads(_attr_text(params["derived"])) if "derived" in params else {}
        walls = {name: _attrs(f[f"walls/{name}"]) for name in ("inner", "outer")}
        for name in walls:
            if "bump_angle0" in f[f"walls/{name}"]:
                walls[name]["bump_angle0"] = f[f"walls/{name}/bump_angle0"][()]
        creator = _attrs(f["h5md/creator"]) if "h5md/creator" in f else {}
        run = Run(
            time=time,
            position=disks["position/value"][()],
            velocity=disks["velocity/value"][()],
            omega=disks["angular_velocity/value"][()],
            radius=disks["radius"][()],
            species=disks["species"][()],
            config=config,
            derived=derived,
            walls=walls,
            shear_start=shear_start,
            creator_version=str(creator.get("version", "unknown")),
        )
        if "contacts" in f:
            c = f["contacts"]
            run.contacts = Contacts(
                offset=c["offset"][()], i=c["i"][()], kind=c["partner_kind"][()], j=c["j"][()],
                normal=c["normal"][()].astype(np.float64), fn=c["fn"][()].astype(np.float64),
                ft=c["ft"][()].astype(np.float64),
            )
        for key in ("initial_position", "compressed_position"):
            if f"scene/{key}" in f:
                run.scene[key] = f[f"scene/{key}"][()]
        run.scene["phases"] = phases
        if "observables" in f:
            for name, g in f["observables"].items():
                unit = _attrs(g).get("unit", _attrs(g["value"]).get("unit", "1"))
                run.observables[name] = (g["time"][()] - shear_start, g["value"][()], str(unit))
    return run
