"""Paper normalisation (Sec. III, docs/data-format.md section 2) and snapshot windows."""
import numpy as np

SPIN_SIGN_CONVENTION = (
    "s = -omega_z d_small / (2 V), V = omega R of the driving ring (signed); "
    "s = +1: a disk rolling without sliding on a counter-clockwise inner wheel; "
    "v_t counter-clockwise positive, divided by V"
)


class ReductionError(ValueError):
    """A run that cannot be reduced with the configured windows."""


def select(times, window, what):
    """Indices of the snapshots of a window {start, end, spacing} (s after shear start).

    A snapshot is kept when it lies in [start, end) on the grid start + k spacing, so a run
    written every 0.1 s and a window spaced 0.2 s uses every other snapshot.
    """
    start, end, spacing = window["start"], window.get("end"), window["spacing"]
    tol = 1e-2 * spacing   # snapshot times sit on the dt grid, off the schedule by <= dt/2
    q = (times - start) / spacing
    keep = (times >= start - tol) & (np.abs(q - np.round(q)) * spacing < tol)
    if end is not None:
        keep &= times < end - tol
    idx = np.flatnonzero(keep)
    if idx.size == 0:
        have = f"{times[0]:.3f}..{times[-1]:.3f} s" if times.size else "none"
        raise ReductionError(
            f"reduce.{what}: no snapshot in window start={start} end={end} spacing={spacing} "
            f"(snapshots at {have} after shear start)")
    return idx


def polar(position, velocity):
    """Radius, unit radial vector and radial/tangential velocity components (last axis 2)."""
    r = np.hypot(position[..., 0], position[..., 1])
    er = position / r[..., None]
    vr = np.sum(velocity * er, axis=-1)
    vt = er[..., 0] * velocity[..., 1] - er[..., 1] * velocity[..., 0]
    return r, er, vr, vt


def normalised(run, idx):
    """Normalised r, v_t, v_r, s of the snapshots idx, each [len(idx), N]."""
    _, v_wall = run.drive
    rp, _, vr, vt = polar(run.position[idx], run.velocity[idx])
    r = (rp - run.r_in) / run.d_small
    spin = -run.omega[idx] * run.d_small / (2.0 * v_wall)
    return r, vt / v_wall, vr / v_wall, spin
