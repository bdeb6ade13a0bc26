"""Claim 13: orientation of the per-disk fabric tensor's major axis (Fig. 20).

Angles in degrees against the radial outward direction, counter-clockwise positive, in
(-90, 90]; 90 and -90 are the same axis. The stored histograms (5-degree bins) are read on the
bins of the fabric_bins rule (shearcell_analysis.fabric.rule_bin_width: a bin width fixed by the
expected count per bin, before any verdict), or on a width a claim's alternative names.
"""
from __future__ import annotations

import numpy as np

from shearcell_analysis.fabric import regroup, rule_bin_width

from . import quantity
from ..values import NotComputable, Profile, Scalar
from ..results import geometry


def samples_per_seed(res, study, ring):
    """Disks (samples) of one seed in the ring: the study's summed fabric_count over its seeds.
    Read from the file itself: a count is not a measurement the seed jackknife should track."""
    ds = res.study(study)
    if "fabric_count" not in ds:
        raise NotComputable(f"{study}.nc has no fabric_count: the bin-width rule needs the samples per ring")
    counts = np.atleast_1d(np.asarray(ds["fabric_count"].values, float))
    if ring >= counts.size:
        raise NotComputable(f"ring {ring} not present in fabric_count")
    seeds = int(ds["seed_count"].values) if "seed_count" in ds and ds["seed_count"].ndim == 0 else 1
    return float(counts[ring]) / max(seeds, 1)


def width_for(res, study, rings, width="rule"):
    """The width to read the histograms of `rings` on: the rule's for the ring with the fewest
    samples (rings compared with each other share one width), or the number given."""
    if width != "rule":
        return float(width)
    return rule_bin_width(min(samples_per_seed(res, study, r) for r in rings))


def _stored(res, study, var, ring):
    da = res.var(study, var)
    if "ring" not in da.dims or "angle" not in da.dims:
        raise NotComputable(f"{var} has dims {da.dims}, need (ring, angle)")
    if ring >= da.sizes["ring"]:
        raise NotComputable(f"ring {ring} not present ({da.sizes['ring']} rings)")
    h = da.isel(ring=ring).transpose("angle")
    return np.asarray(h["angle"].values, float), np.nan_to_num(np.asarray(h.values, float))


def ring_hist(res, study, ring, width):
    """(centres, density) of the ring's histogram on bins of `width` degrees."""
    ang, y = _stored(res, study, "fabric_angle_hist", ring)
    if y.sum() <= 0:
        raise NotComputable(f"ring {ring} histogram is empty")
    try:
        return regroup(ang, y, width)
    except ValueError as e:
        raise NotComputable(str(e)) from e


def ring_hist_err(res, study, ring, width):
    """Standard error of each regrouped bin (seed spread of the stored bins, taken as
    independent), None without one; the checker's seed jackknife recomputes it from the seeds."""
    if "fabric_angle_hist_err" not in res.study(study):
        return None
    ang, e = _stored(res, study, "fabric_angle_hist_err", ring)
    n = max(int(round(width / float(np.median(np.diff(ang))))), 1)
    _, v = regroup(ang, e ** 2, width)
    return np.sqrt(v / n)


def height_at(ang, y, centre):
    """Density of the bin centred nearest to `centre` (circular, period 180)."""
    d = np.abs(((ang - centre) + 90.0) % 180.0 - 90.0)
    return float(y[int(np.argmin(d))])


def literal_asymmetry(res, study, ring, angle, width):
    """(h(+angle) - h(-angle)) / (h(+angle) + h(-angle)) in the file's own angle convention."""
    ang, y = ring_hist(res, study, ring, width)
    hp, hm = height_at(ang, y, angle), height_at(ang, y, -angle)
    if hp + hm <= 0:
        raise NotComputable("no weight near either peak")
    return (hp - hm) / (hp + hm), hp, hm


@quantity("fabric_hist")
def fabric_hist(res, study, ring, bin_width="rule"):
    w = width_for(res, study, [ring], bin_width)
    ang, y = ring_hist(res, study, ring, w)
    return Profile(ang, y, ring_hist_err(res, study, ring, w), {"bin_width": w})


@quantity("fabric_asymmetry")
def fabric_asymmetry(res, study, ring, angle=30.0, relative_to="angle", bin_width="rule"):
    """Asymmetry of the +angle and -angle bins. relative_to = 'rotation' flips the sign for a
    clockwise inner ring, so > 0 always means 'tilted into the direction of rotation'."""
    w = width_for(res, study, [ring], bin_width)
    a, hp, hm = literal_asymmetry(res, study, ring, angle, w)
    details = {"h_plus": hp, "h_minus": hm, "literal": a, "bin_width": w}
    if relative_to == "rotation":
        om = geometry(res.attrs_json(study, "config"))["omega_in"]
        if om == 0:
            raise NotComputable(f"{study}: inner ring does not turn")
        a = a if om > 0 else -a
        details["omega_in"] = om
    return Scalar(a, 0.0, details)


@quantity("fabric_swap")
def fabric_swap(res, a, b, ring=0, angle=30.0, bin_width="rule"):
    """Product of the literal asymmetries of two runs: < 0 when the +/- peaks swap. Both runs
    are read on one width, the wider of the two (the rule gives the run with fewer samples the wider)."""
    w = max(width_for(res, s, [ring], bin_width) for s in (a, b))
    x, *_ = literal_asymmetry(res, a, ring, angle, w)
    y, *_ = literal_asymmetry(res, b, ring, angle, w)
    return Scalar(x * y, 0.0, {a: x, b: y, "bin_width": w})


def contrast(y, samples, noise):
    """Relative spread of a histogram: sqrt of the variance of the bin heights over their mean
    squared. noise = 'poisson' removes what `samples` angles spread evenly would show by chance
    alone, (B - 1) / samples for B bins (a multinomial's expectation), so that a ring with fewer
    disks does not look less homogeneous for its noise."""
    y = np.asarray(y, float)
    c2 = float(np.var(y) / np.mean(y) ** 2)
    if noise == "poisson":
        c2 = (c2 - (y.size - 1) / samples) / (1.0 - 1.0 / samples)
    elif noise != "none":
        raise ValueError(f"noise must be 'poisson' or 'none', not {noise!r}")
    return float(np.sign(c2) * np.sqrt(abs(c2)))


@quantity("fabric_contrast_excess")
def fabric_contrast_excess(res, study, ring, against, bin_width="rule", noise="poisson"):
    """Relative spread of the ring's histogram less the smallest of the `against` rings'
    (< 0: more homogeneous than each of them). All rings on one width; the samples behind each
    histogram are all seeds' (the histogram is their mean). A difference, not a ratio: with the
    noise removed a ring's spread can be zero or below (signed, see `contrast`)."""
    rings = [ring] + list(against)
    w = width_for(res, study, rings, bin_width)
    ds = res.study(study)
    seeds = int(ds["seed_count"].values) if "seed_count" in ds and ds["seed_count"].ndim == 0 else 1

    def one(r):
        _, y = ring_hist(res, study, r, w)
        return contrast(y, samples_per_seed(res, study, r) * seeds, noise)
    c = one(ring)
    others = {r: one(r) for r in against}
    return Scalar(c - min(others.values()), 0.0, {"ring": c, "against": others, "bin_width": w, "noise": noise})
