"""Claim 2: bottom friction stops a lone disk. Reads the kernel's H5 of the one-disk scene."""
from __future__ import annotations

import numpy as np

from . import quantity
from ..values import NotComputable, Scalar


def speed_series(res, rel):
    """(t, |v|, config) of disk 0, t from the first snapshot (the file read by the contract)."""
    t, v, cfg = res.run_file(rel)
    if v.ndim != 3 or v.shape[0] < 3:
        raise NotComputable(f"velocity has shape {v.shape}: need [T >= 3, N, 2]")
    return t, np.hypot(v[:, 0, 0], v[:, 0, 1]), cfg


def stopping_time(t, speed, lo=0.1, hi=0.9):
    """Zero of a straight line fitted to the speed while lo v0 < |v| < hi v0: a constant
    deceleration stops the disk there; the kernel's regularisation below v_reg only shapes
    the last 1e-5 m/s and is left out on purpose."""
    v0 = speed[0]
    sel = (speed > lo * v0) & (speed < hi * v0)
    if np.count_nonzero(sel) < 3:
        raise NotComputable(f"{np.count_nonzero(sel)} snapshots between {lo} and {hi} v0: too few")
    (k, c), cov = np.polyfit(t[sel], speed[sel], 1, cov=True)
    if k >= 0:
        raise NotComputable(f"speed does not decrease (slope {k})")
    ts = -c / k
    # error of -c/k from the fit covariance
    g = np.array([c / k ** 2, -1.0 / k])
    err = float(np.sqrt(g @ cov @ g))
    return float(ts), err, float(-k)


@quantity("stopping_time")
def stop_time(res, path="checks/bottom_stop/run.h5", against="seconds"):
    """Stopping time in s, or (against = 'analytic') its ratio to v0 / (mu_bottom g)."""
    t, speed, cfg = speed_series(res, path)
    ts, err, decel = stopping_time(t, speed)
    details = {"v0": float(speed[0]), "deceleration": decel,
               "first_below_1e-6": float(t[np.argmax(speed < 1e-6)]) if np.any(speed < 1e-6) else None}
    if against == "seconds":
        return Scalar(ts, err, details)
    try:
        mu = float(cfg["bottom_friction"]["mu"])
        g = float(cfg["gravity"])
    except (KeyError, TypeError) as e:
        raise NotComputable(f"run config lacks bottom_friction.mu or gravity: {e}") from e
    expected = speed[0] / (mu * g)
    details["analytic"] = float(expected)
    return Scalar(ts / expected, err / expected, details)
