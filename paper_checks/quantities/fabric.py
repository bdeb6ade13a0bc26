"""Claim 13: orientation of the per-disk fabric tensor's major axis (Fig. 20).

Angles in degrees against the radial outward direction, counter-clockwise positive, in
(-90, 90]; 90 and -90 are the same axis. The paper's wording is tied to a rotation sense: see
`rotation_asymmetry` and the claims' notes.
"""
from __future__ import annotations

import numpy as np

from . import quantity
from ..model import NotComputable, Profile, Scalar
from ..results import geometry


def ring_hist(res, study, ring):
    da = res.var(study, "fabric_angle_hist")
    if "ring" not in da.dims or "angle" not in da.dims:
        raise NotComputable(f"fabric_angle_hist has dims {da.dims}, need (ring, angle)")
    if ring >= da.sizes["ring"]:
        raise NotComputable(f"ring {ring} not present ({da.sizes['ring']} rings)")
    h = da.isel(ring=ring).transpose("angle")
    ang = np.asarray(h["angle"].values, float)
    y = np.nan_to_num(np.asarray(h.values, float))
    if y.sum() <= 0:
        raise NotComputable(f"ring {ring} histogram is empty")
    return ang, y


def ring_hist_err(res, study, ring):
    """Standard error of each bin of the ring's histogram (seed spread), None without one."""
    if "fabric_angle_hist_err" not in res.study(study):
        return None
    e = res.var(study, "fabric_angle_hist_err").isel(ring=ring).transpose("angle")
    return np.nan_to_num(np.asarray(e.values, float))


def height_near(ang, y, centre, halfwidth):
    d = np.abs(((ang - centre) + 90.0) % 180.0 - 90.0)
    sel = d <= halfwidth
    if not np.any(sel):
        raise NotComputable(f"no angle bin within {halfwidth} deg of {centre}")
    return float(y[sel].max())


def literal_asymmetry(res, study, ring, angle, halfwidth):
    """(h(+angle) - h(-angle)) / (h(+angle) + h(-angle)) in the file's own angle convention."""
    ang, y = ring_hist(res, study, ring)
    hp, hm = height_near(ang, y, angle, halfwidth), height_near(ang, y, -angle, halfwidth)
    if hp + hm <= 0:
        raise NotComputable("no weight near either peak")
    return (hp - hm) / (hp + hm), hp, hm


@quantity("fabric_hist")
def fabric_hist(res, study, ring):
    ang, y = ring_hist(res, study, ring)
    return Profile(ang, y, ring_hist_err(res, study, ring))


@quantity("fabric_asymmetry")
def fabric_asymmetry(res, study, ring, angle=30.0, halfwidth=10.0, relative_to="angle"):
    """Asymmetry of the +angle and -angle peaks. relative_to = 'rotation' flips the sign for a
    clockwise inner ring, so > 0 always means 'tilted into the direction of rotation'."""
    a, hp, hm = literal_asymmetry(res, study, ring, angle, halfwidth)
    details = {"h_plus": hp, "h_minus": hm, "literal": a}
    if relative_to == "rotation":
        w = geometry(res.attrs_json(study, "config"))["omega_in"]
        if w == 0:
            raise NotComputable(f"{study}: inner ring does not turn")
        a = a if w > 0 else -a
        details["omega_in"] = w
    return Scalar(a, 0.0, details)


@quantity("fabric_swap")
def fabric_swap(res, a, b, ring=0, angle=30.0, halfwidth=10.0):
    """Product of the literal asymmetries of two runs: < 0 when the +/- peaks swap."""
    x, *_ = literal_asymmetry(res, a, ring, angle, halfwidth)
    y, *_ = literal_asymmetry(res, b, ring, angle, halfwidth)
    return Scalar(x * y, 0.0, {a: x, b: y})


@quantity("fabric_contrast_ratio")
def fabric_contrast_ratio(res, study, ring, against):
    """Relative std of the ring's histogram over the smallest of the `against` rings'
    (< 1: more homogeneous than each of them)."""
    def contrast(r):
        _, y = ring_hist(res, study, r)
        return float(np.std(y) / np.mean(y))
    c = contrast(ring)
    others = {r: contrast(r) for r in against}
    return Scalar(c / min(others.values()), 0.0, {"ring": c, "against": others})
