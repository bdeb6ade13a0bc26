"""Claims 3-7 and 10: the mean tangential velocity profile v_t(r) and how studies move it."""
from __future__ import annotations

import numpy as np

from . import quantity
from .bands import band_value, log_linear_fit, ratio, source_profile
from ..values import NotComputable, ProfilePair, Scalar, Series


@quantity("vt_max_near_wall")
def vt_max_near_wall(res, src, r_max=1.0):
    """The largest v_t in the first layer, r <= r_max (sliding at the wall if < 1)."""
    x, y, err = source_profile(res, src)
    sel = (x <= r_max) & np.isfinite(y)
    if not np.any(sel):
        raise NotComputable(f"no finite v_t at r <= {r_max}")
    i = np.flatnonzero(sel)[np.argmax(y[sel])]
    return Scalar(float(y[i]), 0.0 if err is None else float(err[i]), {"r": float(x[i])})


@quantity("vt_log_fit")
def vt_log_fit(res, src, r_range, what="r2"):
    """Fit ln v_t = c + k r in the band: `slope` gives k, `r2` how straight the semilog line is."""
    x, y, _ = source_profile(res, src)
    k, k_err, r2, n = log_linear_fit(x, y, *r_range)
    details = {"slope": k, "slope_err": k_err, "r2": r2, "points": n}
    if what == "slope":
        return Scalar(k, k_err, details)
    return Scalar(r2, 0.0, details)


@quantity("vt_far_field_level")
def vt_far_field_level(res, src, r_range, var="vt_mean"):
    """Median |v_t| in the band: the level of the flat tail on a semilog plot. `var` picks the
    profile (vt_mean_far: the far-field window, revolutions 2-6 of the reference run)."""
    x, y, err = source_profile(res, src, var, f"{var}_err")
    sel = (x >= r_range[0]) & (x <= r_range[1]) & np.isfinite(y)
    n = int(np.count_nonzero(sel))
    if n == 0:
        raise NotComputable(f"no finite v_t in {r_range}")
    med = float(np.median(np.abs(y[sel])))
    # standard error of a median ~ 1.25 sigma / sqrt(n)
    e = 0.0 if err is None else 1.2533 * float(np.median(err[sel])) / np.sqrt(n)
    return Scalar(med, e, {"points": n})


@quantity("vt_band")
def vt_band(res, src, r_range=None, at=None):
    v, e = band_value(res, src, r_range, at)
    return Scalar(v, e)


@quantity("vt_ratio")
def vt_ratio(res, num, den, r_range=None, at=None):
    """v_t of one run over another's, in a band or at one r."""
    a, ea = band_value(res, num, r_range, at)
    b, eb = band_value(res, den, r_range, at)
    q, e = ratio(a, ea, b, eb)
    return Scalar(q, e, {"numerator": a, "denominator": b})


@quantity("vt_difference")
def vt_difference(res, a, b, r_range=None, at=None):
    """v_t(a) - max over the runs b of v_t(b): > 0 means a lies above all of them."""
    va, ea = band_value(res, a, r_range, at)
    others = [band_value(res, s, r_range, at) for s in (b if isinstance(b, list) else [b])]
    vb, eb = max(others)
    return Scalar(va - vb, float(np.hypot(ea, eb)), {"a": va, "b": [o[0] for o in others]})


@quantity("vt_crossing_pair")
def vt_crossing_pair(res, a, b):
    x1, y1, e1 = source_profile(res, a)
    x2, y2, e2 = source_profile(res, b)
    if x1.shape != x2.shape or not np.allclose(x1, x2):
        y2 = np.interp(x1, x2, y2)
        e2 = None if e2 is None else np.interp(x1, x2, e2)
    lab = lambda s: ",".join(f"{k}={v}" for k, v in (s.get("select") or {}).items()) or s["study"]
    return ProfilePair(x1, y1, y2, e1, e2, (lab(a), lab(b)))


def study_series(res, study, r_range, values=None):
    """Band mean of v_t for each value of the study parameter, by increasing value."""
    dim = res.param_dim(study)
    vals = sorted(values) if values is not None else sorted(res.param_values(study))
    out, errs = [], []
    for v in vals:
        m, e = band_value(res, {"study": study, "select": {dim: v}}, r_range)
        out.append(m)
        errs.append(e)
    return vals, out, errs, dim


@quantity("vt_study_series")
def vt_study_series(res, study, r_range, values=None):
    vals, out, errs, dim = study_series(res, study, r_range, values)
    return Series(out, errs, [f"{dim}={v:g}" for v in vals])


@quantity("vt_study_spread")
def vt_study_spread(res, study, r_range, values=None):
    """(max - min) / mean of the band means across the study: 0 means no influence."""
    vals, out, errs, _ = study_series(res, study, r_range, values)
    if len(out) < 2:
        raise NotComputable(f"{study}: need at least 2 runs, have {len(out)}")
    out, errs = np.asarray(out), np.asarray(errs)
    mean = float(np.mean(out))
    if mean <= 0:
        raise NotComputable(f"mean band v_t is {mean}: no shear to compare")
    spread = float(out.max() - out.min()) / mean
    e = float(np.hypot(errs[np.argmax(out)], errs[np.argmin(out)])) / mean
    return Scalar(spread, e, {"values": vals, "band_means": out.tolist()})


def _study_band(res, study, r_range, values):
    da = res.var(study, "vt_mean")
    dim = res.param_dim(study)
    if values is not None:
        keep = [v for v in np.asarray(da[dim].values, float) if np.any(np.isclose(v, values, rtol=1e-3))]
        if len(keep) != len(values):
            raise NotComputable(f"{study}: {dim} values {values} not all among {da[dim].values.tolist()}")
        da = da.sel({dim: keep})
    if dim not in da.dims or da.sizes[dim] < 2:
        raise NotComputable(f"{study}: need at least 2 runs along {dim}")
    sub = da.where((da["r"] >= r_range[0]) & (da["r"] <= r_range[1]), drop=True)
    if sub.size == 0:
        raise NotComputable(f"no points in {r_range}")
    return sub, dim


@quantity("vt_study_max_difference")
def vt_study_max_difference(res, study, r_range, values=None):
    """Largest |v_t difference| between any two runs of the study at any r in the band: what
    a linear plot shows as two curves apart."""
    sub, dim = _study_band(res, study, r_range, values)
    diff = (sub.max(dim) - sub.min(dim)).values
    i = int(np.nanargmax(diff))
    return Scalar(float(diff[i]), 0.0, {"r": float(sub["r"].values[i])})


@quantity("vt_study_max_log_ratio")
def vt_study_max_log_ratio(res, study, r_range, values=None):
    """Largest |log10 of the ratio| of two runs' v_t at any r in the band, over the points where
    every run's v_t is positive: what a semilog plot shows as two curves apart (a decade is one
    tick spacing)."""
    sub, dim = _study_band(res, study, r_range, values)
    y = np.asarray(sub.transpose(dim, "r").values, float)
    ok = np.all(np.isfinite(y) & (y > 0), axis=0)
    if not np.any(ok):
        raise NotComputable(f"no r in {r_range} where every run's v_t is positive")
    ly = np.log10(y[:, ok])
    spread = ly.max(axis=0) - ly.min(axis=0)
    i = int(np.argmax(spread))
    return Scalar(float(spread[i]), 0.0, {"r": float(sub["r"].values[ok][i]), "points": int(ok.sum())})
