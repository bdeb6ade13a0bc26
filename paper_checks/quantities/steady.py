"""Claim 15: a steady state after the first revolution, tested as the absence of a trend in
v_t over the snapshot blocks (vt_block)."""
from __future__ import annotations

import numpy as np

from . import quantity
from ..model import NotComputable, Scalar


@quantity("block_trend")
def block_trend(res, study, r_range, select=None):
    """|t| of the least-squares slope of the band-mean v_t against block index.
    The slope's error comes from the scatter of the blocks about the line, so |t| > 2 means a
    drift the block-to-block noise cannot explain."""
    da = res.var(study, "vt_block", select)
    if set(da.dims) != {"block", "r"}:
        raise NotComputable(f"vt_block has dims {da.dims}, need (block, r)")
    band = da.where((da["r"] >= r_range[0]) & (da["r"] <= r_range[1]), drop=True)
    if band.sizes.get("r", 0) == 0:
        raise NotComputable(f"no profile positions in r ∈ {r_range}")
    y = np.asarray(band.mean("r", skipna=True).values, float)
    y = y[np.isfinite(y)]
    n = y.size
    if n < 4:
        raise NotComputable(f"{n} blocks: need at least 4 to tell a trend from noise")
    b = np.arange(n, dtype=float)
    k, c = np.polyfit(b, y, 1)
    resid = y - (k * b + c)
    s2 = float(np.sum(resid ** 2)) / (n - 2)
    k_err = np.sqrt(s2 / np.sum((b - b.mean()) ** 2))
    mean = float(np.mean(y))
    drift = float(k * (n - 1) / mean) if mean else float("nan")
    if k_err == 0:
        t = 0.0 if k == 0 else float("inf")
    else:
        t = abs(k) / k_err
    return Scalar(float(t), 0.0, {"slope_per_block": float(k), "relative_drift_over_run": drift,
                                  "blocks": n}, is_statistic=True)
