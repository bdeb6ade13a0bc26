"""Claim 15: a steady state after the first revolution, tested as a drift of v_t over the
snapshot blocks (vt_block) small enough that it could not be recognised.

"No systematic change recognised" is an equivalence statement, not the absence of a significant
trend: a noisy run would pass a trend test by having wide errors. So the quantity is the size of
the change, the relative change of the band-mean v_t from the first block to the last along the
least-squares line, and its relation (claims.yaml) asks the whole interval to lie inside the
house's bound for "unchanged". Its standard error is the line's (the blocks' scatter about it)
and, through the checker's seed jackknife, the seed-to-seed spread of the change: a drift that
one seed shows and another does not is not systematic.

"After the first revolution" compares what the paper averages, a revolution's worth of snapshots,
revolution by revolution: each block must span at least one revolution of the driving ring and
start after the first (rule whole_revolutions in claims.yaml). A run with one revolution after
the first cannot show that, however many blocks it is cut into, and is NOT COMPUTABLE."""
from __future__ import annotations

import numpy as np

from paper_checks.revolutions import line

from . import quantity
from ..values import NotComputable, Scalar
from ..results import geometry, pick

# snapshots are discrete: a block one snapshot short of a revolution still spans it
REVOLUTION_SLACK = 0.01


def _band_blocks(res, study, r_range, select):
    da = res.var(study, "vt_block", select)
    if set(da.dims) != {"block", "r"}:
        raise NotComputable(f"vt_block has dims {da.dims}, need (block, r)")
    band = da.where((da["r"] >= r_range[0]) & (da["r"] <= r_range[1]), drop=True)
    if band.sizes.get("r", 0) == 0:
        raise NotComputable(f"no profile positions in r ∈ {r_range}")
    y = np.asarray(band.mean("r", skipna=True).values, float)
    return y[np.isfinite(y)]


def revolution_blocks(res, study, select=None):
    """Raises NotComputable unless every block spans at least one revolution of the driving ring
    and the first starts after the first revolution; returns the blocks' length in revolutions."""
    ds = res.study(study)
    if "block_start" not in ds:
        raise NotComputable(f"{study}.nc has no block_start: cannot tell whether its blocks are whole revolutions")
    # the block times are the schedule's, not a measurement: read past the seed bookkeeping
    start = np.atleast_1d(np.asarray(pick(ds["block_start"], select, f"{study}.nc").values, float))
    g = geometry(res.attrs_json(study, "config"))
    omega = g["omega_in"] if g["omega_in"] != 0 else g["omega_out"]
    if omega == 0:
        raise NotComputable(f"{study}: neither ring turns")
    period = 2 * np.pi / abs(omega)
    if start.size < 2:
        raise NotComputable(f"{study}: {start.size} block(s)")
    length = float(np.min(np.diff(start))) / period
    first = float(start[0]) / period
    if length < 1 - REVOLUTION_SLACK or first < 1 - REVOLUTION_SLACK:
        after = start.size * length
        raise NotComputable(f"{study}: blocks of {length:.2f} revolutions from revolution {first + 1:.2f} "
                            f"({after:.2f} revolutions after the first in all): 'after the first revolution "
                            "… no systematic change' needs blocks of whole revolutions after the first; "
                            "a run with more revolutions (and reduce.steady_blocks that cut them so) can tell")
    return length


@quantity("block_drift")
def block_drift(res, study, r_range, select=None):
    """(v_last − v_first) / mean v of the band-mean v_t along its straight line over the blocks,
    each block at least a revolution long (revolution_blocks)."""
    revs = revolution_blocks(res, study, select)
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
                   "block_means": [float(v) for v in y], "t_of_trend": float(t),
                   "block_revolutions": revs})
