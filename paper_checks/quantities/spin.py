"""Claim 8: the mean spin s(r) alternates in sign near the wheel (layers rolling on each other)."""
from __future__ import annotations

import numpy as np

from . import quantity
from .bands import source_profile
from ..values import NotComputable, Profile, Series


@quantity("spin_profile")
def spin_profile(res, src):
    x, y, err = source_profile(res, src, "spin_mean", "spin_mean_err")
    return Profile(x, y, err)


@quantity("spin_lobe_amplitudes")
def spin_lobe_amplitudes(res, src, r_range, min_abs):
    """max |s| of each run of one sign (a lobe) in the band, from the wall outwards.
    Points with |s| <= min_abs are noise and neither start nor split a lobe."""
    x, y, err = source_profile(res, src, "spin_mean", "spin_mean_err")
    sel = (x > r_range[0]) & (x < r_range[1]) & np.isfinite(y) & (np.abs(y) > min_abs)
    xs, ys = x[sel], y[sel]
    es = np.zeros_like(ys) if err is None else np.nan_to_num(err[sel])
    if xs.size == 0:
        raise NotComputable(f"no |s| > {min_abs} in {r_range}")
    lobes, start = [], 0
    for i in range(1, xs.size + 1):
        if i == xs.size or np.sign(ys[i]) != np.sign(ys[start]):
            seg = slice(start, i)
            k = start + int(np.argmax(np.abs(ys[seg])))
            lobes.append((float(np.mean(xs[seg])), float(abs(ys[k])), float(es[k])))
            start = i
    if len(lobes) < 2:
        raise NotComputable(f"only {len(lobes)} lobe(s) of one sign: no oscillation to measure")
    return Series([a for _, a, _ in lobes], [e for _, _, e in lobes], [f"r≈{c:.2f}" for c, _, _ in lobes])
