"""Claim 15: a steady state after the first revolution, tested as a drift of v_t over the
snapshot blocks (vt_block) small enough that it could not be recognised.

"No systematic change recognised" is an equivalence statement, not the absence of a significant
trend: a noisy run would pass a trend test by having wide errors. So the quantity is the size of
the change, the relative change of the band-mean v_t from the first block to the last along the
least-squares line, and its relation (claims.yaml) asks the whole interval to lie inside the
house's bound for "unchanged". Its standard error is the line's (the blocks' scatter about it)
and, through the checker's seed jackknife, the seed-to-seed spread of the change: a drift that
one seed shows and another does not is not systematic."""
from __future__ import annotations

import numpy as np

from shearcell_analysis.revolutions import line

from . import quantity
from ..model import NotComputable, Scalar


def _band_blocks(res, study, r_range, select):
    da = res.var(study, "vt_block", select)
    if set(da.dims) != {"block", "r"}:
        raise NotComputable(f"vt_block has dims {da.dims}, need (block, r)")
    band = da.where((da["r"] >= r_range[0]) & (da["r"] <= r_range[1]), drop=True)
    if band.sizes.get("r", 0) == 0:
        raise NotComputable(f"no profile positions in r ∈ {r_range}")
    y = np.asarray(band.mean("r", skipna=True).values, float)
    return y[np.isfinite(y)]


@quantity("block_drift")
def block_drift(res, study, r_range, select=None):
    """(v_last − v_first) / mean v of the band-mean v_t along its straight line over the blocks."""
    y = _band_blocks(res, study, r_range, select)
    n = y.size
    if n < 4:
        raise NotComputable(f"{n} blocks: need at least 4 to tell a drift from noise")
    k, k_err, mean = line(y)
    if mean == 0:
        raise NotComputable("the band-mean v_t is zero: a relative change is undefined")
    span = (n - 1) / abs(mean)
    t = abs(k) / k_err if k_err else (0.0 if k == 0 else float("inf"))
    return Scalar(k * span, k_err * span,
                  {"slope_per_block": k, "band_mean": mean, "blocks": n,
                   "block_means": [float(v) for v in y], "t_of_trend": float(t)})
