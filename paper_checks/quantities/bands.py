"""Profile arithmetic shared by the quantity modules: band means, values at r, log fits."""
from __future__ import annotations

import numpy as np

from ..values import NotComputable
from ..results import geometry, profile_arrays


def source_profile(res, src, var="vt_mean", err_var="vt_mean_err"):
    """(r, y, err) of `var` in src = {study, select}; err None when the file has no estimate."""
    study, select = src["study"], src.get("select")
    da = res.var(study, var, select)
    err = None
    if err_var and err_var in res.study(study):
        err = res.var(study, err_var, select)
    return profile_arrays(da, err)


def band_mean(x, y, err, lo, hi):
    """Mean of y over lo <= x <= hi and its standard error (windows taken as independent)."""
    sel = (x >= lo) & (x <= hi) & np.isfinite(y)
    n = int(np.count_nonzero(sel))
    if n == 0:
        raise NotComputable(f"no finite points in r ∈ [{lo}, {hi}]")
    e = 0.0 if err is None else float(np.sqrt(np.nansum(err[sel] ** 2)) / n)
    return float(np.mean(y[sel])), e


def value_at(x, y, err, r):
    """Linear interpolation at r; the error of the nearer neighbour."""
    ok = np.isfinite(y)
    x, y = x[ok], y[ok]
    if x.size < 2 or not (x.min() <= r <= x.max()):
        raise NotComputable(f"r = {r} outside the profile's finite range")
    e = 0.0 if err is None else float(err[ok][np.argmin(np.abs(x - r))])
    return float(np.interp(r, x, y)), e


def band_value(res, src, r_range=None, at=None, var="vt_mean", err_var="vt_mean_err"):
    x, y, err = source_profile(res, src, var, err_var)
    if at is not None:
        return value_at(x, y, err, at)
    return band_mean(x, y, err, *r_range)


def ratio(a, ea, b, eb):
    if b == 0 or not np.isfinite(b):
        raise NotComputable(f"denominator is {b}")
    q = a / b
    return q, abs(q) * float(np.hypot(ea / a if a else 0.0, eb / b))


def log_linear_fit(x, y, lo, hi):
    """Least-squares fit of ln y = c + k x over lo <= x <= hi, positive y only.
    Returns slope, slope error, R^2 and the number of points."""
    sel = (x >= lo) & (x <= hi) & np.isfinite(y) & (y > 0)
    n = int(np.count_nonzero(sel))
    if n < 3:
        raise NotComputable(f"{n} positive points in [{lo}, {hi}]: too few for a log fit")
    xs, ly = x[sel], np.log(y[sel])
    A = np.vstack([xs, np.ones_like(xs)]).T
    coef, *_ = np.linalg.lstsq(A, ly, rcond=None)
    resid = ly - A @ coef
    ss_tot = float(np.sum((ly - ly.mean()) ** 2))
    r2 = 1.0 - float(np.sum(resid ** 2)) / ss_tot if ss_tot > 0 else 0.0
    s2 = float(np.sum(resid ** 2)) / max(n - 2, 1)
    k_err = float(np.sqrt(s2 / np.sum((xs - xs.mean()) ** 2)))
    return float(coef[0]), k_err, r2, n


def gap_in_d(res, study):
    """Width of the gap in units of d_small, from the study's resolved config."""
    g = geometry(res.attrs_json(study, "config"))
    return (g["r_out"] - g["r_in"]) / g["d_small"]


def resolve_range(res, study, r_range, from_outer=False):
    """A band given as distances from the outer wall becomes one in r."""
    if not from_outer:
        return r_range
    w = gap_in_d(res, study)
    return [w - r_range[1], w - r_range[0]]
