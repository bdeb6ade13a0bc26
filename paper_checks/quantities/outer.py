"""Claim 12: with the outer ring turning, the packing beyond the first few layers turns with it
like a solid block."""
from __future__ import annotations

import numpy as np

from . import quantity
from .bands import resolve_range, source_profile
from ..values import NotComputable, Scalar
from ..results import geometry


@quantity("corotation")
def corotation(res, study, r_range, from_outer=False):
    """Mean over the band of the disks' angular velocity over the outer ring's.
    v_t is normalised by |omega_out| R_out (docs/data-format.md §2), so a solid block has
    v_t = sign(omega_out) r' / R_out with r' = R_in + r d_small; the ratio is 1 there."""
    g = geometry(res.attrs_json(study, "config"))
    if g["omega_out"] == 0:
        raise NotComputable(f"{study}: the outer ring does not turn")
    lo, hi = resolve_range(res, study, r_range, from_outer)
    x, y, err = source_profile(res, {"study": study})
    solid = np.sign(g["omega_out"]) * (g["r_in"] + x * g["d_small"]) / g["r_out"]
    sel = (x >= lo) & (x <= hi) & np.isfinite(y)
    n = int(np.count_nonzero(sel))
    if n == 0:
        raise NotComputable(f"no points in [{lo:.2f}, {hi:.2f}]")
    q = y[sel] / solid[sel]
    e = 0.0 if err is None else float(np.sqrt(np.sum((err[sel] / solid[sel]) ** 2)) / n)
    return Scalar(float(q.mean()), e, {"min": float(q.min()), "band": [lo, hi], "points": n})
