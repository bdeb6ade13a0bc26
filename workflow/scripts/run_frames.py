"""One snapshot at a time from a run.h5, for the movie and the XDMF sidecars.

A thin layer over the data contract's reader (shearcell_analysis/contract/frames.py, RunFrames):
the time-independent parts once, each frame's positions, velocities, spins and contacts when
asked, so that a 3000-snapshot reference run (490 MB) is never in memory at once. Adds what a
viewer needs: the signed wall speed, the rings' angles, the per-disk normal stress.
"""
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from shearcell_analysis import contract, stress  # noqa: E402


@dataclass
class Frame:
    index: int
    time: float                   # s after the start of shear
    position: np.ndarray          # [N, 2] m, ring centre at the origin
    velocity: np.ndarray          # [N, 2] m s-1
    omega: np.ndarray             # [N] s-1, counter-clockwise positive
    radius: np.ndarray            # [N] m
    contacts: contract.Contacts = None   # this frame's contacts (offset [0, M]) or None

    def normal_stress(self):
        """Per-disk mean normal stress -tr(sigma)/2 (N m-1), the analysis' definition."""
        sigma = stress.disk_stress(self.position, self.radius, self.contacts, self.contacts.snapshot(0))
        return stress.normal_stress(sigma)


class RunInfo:
    """The time-independent part of a run, and what a viewer derives from it."""

    def __init__(self, run, title):
        self.path = run.path
        self.time = np.asarray(run.time)          # [T] snapshot times, s after the start of the measured phase
        self.radius = np.asarray(run.radius)
        self.species = np.asarray(run.species)
        self.config = run.config
        self.measured_start = run.measured_start
        self.has_contacts = run.contacts is not None
        self.title = title
        self.geometry = run.geometry
        self.walls = {}
        for ring in contract.WALLS:
            w = run.walls[ring]
            self.walls[ring] = {k: float(w[k]) for k in ("radius", "omega", "bump_radius", "bump_offset")}
            self.walls[ring]["bump_angle0"] = np.asarray(w.get("bump_angle0", np.zeros(0)), float)

    @property
    def drive_ring(self):
        return self.geometry.drive[0]

    @property
    def wall_speed(self):
        """Signed omega R of the driving ring (docs/data-format.md section 2); 1 if none turns."""
        return self.geometry.drive[1] or 1.0

    def ring_angle(self, ring, t):
        """Angle (rad) the ring has turned since the start of shear, at t s after it: the rings
        are driven at their constant omega from the start of shear (the kernel's
        /observables/inner_ring_angle agrees; tests/test_movies_workflow.py checks it)."""
        return self.walls[ring]["omega"] * t


class Frames:
    """`with open_frames(path) as fr:` then `fr.run` (RunInfo), `len(fr)`, `fr.frame(k)` (Frame)."""

    def __init__(self, path, title=None):
        self._rf = contract.RunFrames(path)
        self.run = RunInfo(self._rf.run, title or f"run {Path(path).parent.name}")

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        self._rf.close()

    def __len__(self):
        return len(self._rf)

    def frame(self, k):
        s = self._rf.snapshot(k)
        return Frame(s.index, s.time, s.position, s.velocity, s.omega, self.run.radius, s.contacts)

    def layout(self):
        """Path, shape and dtype of each snapshot dataset; the snapshot times as the file has
        them (s since the start of the simulation); and the numbers a viewer normalises with."""
        datasets = {key: {"path": p, "shape": shape, "dtype": dtype}
                    for key, (p, shape, dtype) in self._rf.datasets().items() if key != "time"}
        run, g = self.run, self.run.geometry
        meta = {"measured_start": run.measured_start, "r_in": g.r_in, "r_out": g.r_out, "d_small": g.d_small,
                "omega_in": run.walls["inner"]["omega"], "omega_out": run.walls["outer"]["omega"],
                "driving_ring": run.drive_ring, "wall_speed": run.wall_speed}
        return {"datasets": datasets, "times": [float(t) for t in self._rf.stored_time],
                "n_disks": int(run.radius.size), "meta": meta}


def open_frames(path, title=None):
    return Frames(path, title)
