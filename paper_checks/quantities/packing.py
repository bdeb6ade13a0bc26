"""Claim 11: the packing fraction phi(r): layering with a period of about one diameter in the
shear zone and at the outer wall, dilated next to the wheel, about flat in between."""
from __future__ import annotations

import numpy as np

from . import quantity
from .bands import resolve_range
from ..values import NotComputable, Scalar
from ..results import profile_arrays


def phi_profile(res, study, select=None):
    x, y, _ = profile_arrays(res.var(study, "phi", select))
    ok = np.isfinite(y)
    return x[ok], y[ok]


def dominant_period(x, y, periods):
    """Trial period whose sine fit (plus a straight line, which absorbs the dilatancy trend)
    explains most of the variance; returns (period, fraction of variance explained)."""
    base = np.vstack([np.ones_like(x), x]).T
    resid0 = y - base @ np.linalg.lstsq(base, y, rcond=None)[0]
    ss0 = float(np.sum(resid0 ** 2))
    if ss0 <= 0:
        raise NotComputable("phi(r) is flat: no oscillation")
    best = (None, -1.0)
    for p in periods:
        k = 2 * np.pi / p
        A = np.hstack([base, np.vstack([np.sin(k * x), np.cos(k * x)]).T])
        resid = y - A @ np.linalg.lstsq(A, y, rcond=None)[0]
        gain = 1.0 - float(np.sum(resid ** 2)) / ss0
        if gain > best[1]:
            best = (float(p), gain)
    return best


@quantity("phi_period")
def phi_period(res, study, r_range, from_outer=False, periods=(0.4, 2.5, 0.01), what="period"):
    """The dominant period of phi(r) in the band (what = 'period'), or the fraction of phi's
    variance about its trend that a sine of that period carries (what = 'strength')."""
    lo, hi = resolve_range(res, study, r_range, from_outer)
    x, y = phi_profile(res, study)
    sel = (x >= lo) & (x <= hi)
    if np.count_nonzero(sel) < 8:
        raise NotComputable(f"{np.count_nonzero(sel)} phi bins in [{lo:.2f}, {hi:.2f}]: too few")
    # a period longer than half the band cannot be told from a trend
    trial = np.arange(periods[0], min(periods[1], (hi - lo) / 2) + 1e-9, periods[2])
    p, gain = dominant_period(x[sel], y[sel], trial)
    details = {"period": p, "variance_explained": gain, "band": [lo, hi]}
    if what == "strength":
        return Scalar(gain, 0.0, details)
    return Scalar(p, periods[2], details, resolution=True)   # the trial grid's step


@quantity("phi_band_difference")
def phi_band_difference(res, study, inner, outer):
    """Mean phi in the inner band minus that in the outer band (< 0: dilated near the wheel)."""
    x, y = phi_profile(res, study)
    a = y[(x >= inner[0]) & (x <= inner[1])]
    b = y[(x >= outer[0]) & (x <= outer[1])]
    if a.size == 0 or b.size == 0:
        raise NotComputable("a band holds no phi bins")
    return Scalar(float(a.mean() - b.mean()), 0.0, {"inner": float(a.mean()), "outer": float(b.mean())})


@quantity("phi_flatness")
def phi_flatness(res, study, r_range, window=2.0):
    """(max - min) / mean of the running mean of phi (window in units of d_small) in the band."""
    x, y = phi_profile(res, study)
    if x.size < 3:
        raise NotComputable("too few phi bins")
    dx = float(np.median(np.diff(x)))
    n = max(int(round(window / dx)), 1)
    run = np.convolve(y, np.ones(n) / n, mode="valid")
    xr = np.convolve(x, np.ones(n) / n, mode="valid")
    sel = (xr >= r_range[0]) & (xr <= r_range[1])
    if not np.any(sel):
        raise NotComputable(f"no running-mean points in {r_range}")
    seg = run[sel]
    return Scalar(float((seg.max() - seg.min()) / seg.mean()), 0.0, {"window_bins": n})
