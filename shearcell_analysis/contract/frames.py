"""A run file read one snapshot at a time (the movies, the XDMF sidecars)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .checksum import verify_result
from .errors import ContractError
from .names import CONTACTS, DISKS, MASS, POSITION, RADIUS, SPECIES, TIME_SERIES
from .runfile import Contacts, _read_run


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
            self._contact_time = self._f[f"{CONTACTS}/time"][()] - self.run.measured_start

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
