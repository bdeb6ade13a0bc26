"""phi(r): the area of the disks inside each radial ring, from exact circle-circle overlaps.

Counting disk centres would put a disk's whole area into one ring and smear the one-diameter
oscillations the paper shows; the exact area of a disk inside a circle of radius R is the
lens area of two circles.
"""
import numpy as np


def area_inside(c, a, R):
    """Area of a disk (centre at distance c from the origin, radius a) inside |x| < R.

    Broadcasts over c, a, R.
    """
    c, a, R = np.broadcast_arrays(np.asarray(c, float), np.asarray(a, float), np.asarray(R, float))
    out = np.zeros(c.shape)
    full = c + a <= R
    out[full] = np.pi * a[full] ** 2
    cover = (R <= a - c) & ~full           # the circle |x| < R lies inside the disk
    out[cover] = np.pi * R[cover] ** 2
    lens = ~full & ~cover & (c < R + a) & (R > 0)
    cl, al, Rl = c[lens], a[lens], R[lens]
    with np.errstate(invalid="ignore"):
        x1 = np.clip((cl ** 2 + al ** 2 - Rl ** 2) / (2 * cl * al), -1, 1)
        x2 = np.clip((cl ** 2 + Rl ** 2 - al ** 2) / (2 * cl * Rl), -1, 1)
        k = (-cl + al + Rl) * (cl + al - Rl) * (cl - al + Rl) * (cl + al + Rl)
    out[lens] = al ** 2 * np.arccos(x1) + Rl ** 2 * np.arccos(x2) - 0.5 * np.sqrt(np.maximum(k, 0))
    return out


def ring_area_fraction(centre_dist, radius, edges):
    """Disk area fraction in the rings between consecutive radii `edges` (uniform spacing).

    centre_dist [S, N] (any shape) and radius (broadcastable) in m; edges [K+1] in m.
    Returns the fraction averaged over the first axis (snapshots) when centre_dist is 2-D.
    Only the few edges a disk straddles are evaluated: the others give 0 or its full area.
    """
    c = np.ravel(centre_dist)
    a = np.ravel(np.broadcast_to(radius, np.shape(centre_dist)))
    n_snap = np.shape(centre_dist)[0] if np.ndim(centre_dist) > 1 else 1
    h = edges[1] - edges[0]
    nbins = edges.size - 1
    span = int(np.ceil(2 * a.max() / h)) + 2
    total = np.zeros(nbins)
    # in chunks: the reference run has ~10^6 disk samples times ~30 edges each
    chunk = max(1, 2_000_000 // (span + 1))
    for lo in range(0, c.size, chunk):
        cc, aa = c[lo:lo + chunk], a[lo:lo + chunk]
        k0 = np.floor((cc - aa - edges[0]) / h).astype(int)        # an edge at or below c - a
        ks = k0[:, None] + np.arange(span + 1)[None, :]
        Rk = edges[0] + ks * h
        inside = area_inside(cc[:, None], aa[:, None], np.maximum(Rk, 0.0))
        ring = np.diff(inside, axis=1)                              # area in ring ks[:, :-1]
        rings = ks[:, :-1]
        ok = (rings >= 0) & (rings < nbins)
        total += np.bincount(rings[ok], weights=ring[ok], minlength=nbins)
    ring_area = np.pi * (edges[1:] ** 2 - edges[:-1] ** 2)
    return total / (n_snap * ring_area)


def running_mean(x, width_bins):
    """Centred running mean over width_bins bins, NaN-aware, same length as x."""
    w = max(int(width_bins), 1)
    kernel = np.ones(w)
    good = np.isfinite(x)
    num = np.convolve(np.where(good, x, 0.0), kernel, mode="same")
    den = np.convolve(good.astype(float), kernel, mode="same")
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(den > 0, num / den, np.nan)
