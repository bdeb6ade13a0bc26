"""Claim 9: fluctuations. rms(v_t) falls fast in the shear zone and slowly outside; the velocity
distributions at r = 1, 4, 10 narrow outwards and have heavier than Gaussian (exponential) flanks."""
from __future__ import annotations

import numpy as np

from . import quantity
from .bands import log_linear_fit, source_profile
from ..values import NotComputable, Scalar, Series


def linear_fit(x, y, lo, hi):
    """Least-squares slope of y over lo <= x <= hi and its standard error."""
    sel = (x >= lo) & (x <= hi) & np.isfinite(y)
    n = int(np.count_nonzero(sel))
    if n < 3:
        raise NotComputable(f"{n} finite points in [{lo}, {hi}]: too few for a slope")
    xs, ys = x[sel], y[sel]
    k, c = np.polyfit(xs, ys, 1)
    resid = ys - (k * xs + c)
    s2 = float(np.sum(resid ** 2)) / max(n - 2, 1)
    return float(k), float(np.sqrt(s2 / np.sum((xs - xs.mean()) ** 2)))


@quantity("rms_slope_ratio")
def rms_slope_ratio(res, src, inner, outer, var="vt_rms", scale="log"):
    """|slope| of rms(r) in the inner band over that in the outer band: of ln rms for
    scale = 'log' (a semilog plot: 1 for one exponential throughout), of rms itself for
    scale = 'linear' (what a linear plot such as Fig. 12 shows as steep or slow)."""
    x, y, _ = source_profile(res, src, var, None)
    if scale == "log":
        k_in, e_in, _, _ = log_linear_fit(x, y, *inner)
        k_out, e_out, _, _ = log_linear_fit(x, y, *outer)
    elif scale == "linear":
        k_in, e_in = linear_fit(x, y, *inner)
        k_out, e_out = linear_fit(x, y, *outer)
    else:
        raise ValueError(f"scale must be 'log' or 'linear', not {scale!r}")
    if k_out == 0:
        raise NotComputable("outer slope is exactly 0")
    q = abs(k_in) / abs(k_out)
    err = q * float(np.hypot(e_in / k_in if k_in else 0.0, e_out / k_out))
    return Scalar(q, err, {"slope_inner": k_in, "slope_outer": k_out, "scale": scale})


@quantity("rms_over_mean")
def rms_over_mean(res, src, r_range, statistic="median"):
    """rms(v_t) / |<v_t>| in the band: > 1 means fluctuations exceed the flow. statistic =
    'median': the median of the pointwise ratio; 'band_means': the band mean of rms over the
    band mean of |v_t|."""
    x, rms, _ = source_profile(res, src, "vt_rms", None)
    _, mean, _ = source_profile(res, src, "vt_mean", None)
    sel = (x >= r_range[0]) & (x <= r_range[1]) & np.isfinite(rms) & np.isfinite(mean) & (mean != 0)
    if not np.any(sel):
        raise NotComputable(f"no usable points in {r_range}")
    if statistic == "median":
        value = float(np.median(rms[sel] / np.abs(mean[sel])))
    elif statistic == "band_means":
        value = float(np.mean(rms[sel]) / np.mean(np.abs(mean[sel])))
    else:
        raise ValueError(f"statistic must be 'median' or 'band_means', not {statistic!r}")
    return Scalar(value, 0.0, {"points": int(np.count_nonzero(sel)), "statistic": statistic})


def pdf_at(res, study, var, r_pdf, select=None):
    """The binned density `var` of a study at the ring r_pdf (a DataArray over its bins)."""
    da = res.var(study, var, select)
    if "r_pdf" not in da.dims:
        raise NotComputable(f"{var} has no r_pdf dim")
    rp = np.asarray(da["r_pdf"].values, float)
    hit = np.flatnonzero(np.isclose(rp, r_pdf))
    if hit.size == 0:
        raise NotComputable(f"{var}: r_pdf = {r_pdf} not among {rp.tolist()}")
    return da.isel(r_pdf=int(hit[0]))


def pdf_moments(res, study, var, r_pdf, select=None):
    """Mean, variance and excess kurtosis of the binned density p(x) at ring r_pdf."""
    p = pdf_at(res, study, var, r_pdf, select)
    if p.ndim != 1:
        raise NotComputable(f"{var}: expected one bin dim, got {p.dims}")
    bins = p.dims[0]
    c = np.asarray(p[bins].values, float)
    w = np.gradient(c) if c.size > 1 else np.ones_like(c)
    mass = np.nan_to_num(np.asarray(p.values, float)) * np.abs(w)
    total = mass.sum()
    if total <= 0:
        raise NotComputable(f"{var} at r = {r_pdf} is empty")
    q = mass / total
    mu = float(np.sum(q * c))
    var_ = float(np.sum(q * (c - mu) ** 2))
    if var_ <= 0:
        raise NotComputable(f"{var} at r = {r_pdf} has zero width")
    kurt = float(np.sum(q * (c - mu) ** 4)) / var_ ** 2 - 3.0
    return mu, var_, kurt


@quantity("pdf_widths")
def pdf_widths(res, study, var, r_pdf=(1, 4, 10)):
    """Standard deviation of the distribution at each ring, outwards."""
    sd = [float(np.sqrt(pdf_moments(res, study, var, r)[1])) for r in r_pdf]
    return Series(sd, [0.0] * len(sd), [f"r={r:g}" for r in r_pdf])


@quantity("pdf_excess_kurtosis")
def pdf_excess_kurtosis(res, study, var, r_pdf=(4, 10)):
    """The smallest excess kurtosis over the rings: 0 for a Gaussian, 3 for exponential flanks."""
    ks = {r: pdf_moments(res, study, var, r)[2] for r in r_pdf}
    r_min = min(ks, key=ks.get)
    return Scalar(ks[r_min], 0.0, {"by_ring": {str(k): v for k, v in ks.items()}, "ring": r_min})
