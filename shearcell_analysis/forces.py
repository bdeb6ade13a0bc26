"""p(f/<f>) of normal contact forces on log bins, and the exponential tail's exponent."""
import numpy as np


def force_pdf(f, lo, hi, bins):
    """Density of x = f/<f> on log-spaced bins; normalised over all samples, so that the
    integral over every x (inside and outside [lo, hi]) is 1. Returns edges, density, <f>."""
    f = np.asarray(f, float)
    f = f[f > 0]
    mean = f.mean()
    x = f / mean
    edges = np.logspace(np.log10(lo), np.log10(hi), bins + 1)
    counts, _ = np.histogram(x, bins=edges)
    density = counts / (x.size * np.diff(edges))
    return edges, density, mean, counts


def tail_exponent(x, x_min):
    """Maximum-likelihood exponent b of p(x) ~ exp(-b x) for x >= x_min, and its error.

    An exponential is memoryless, so x - x_min is exponential with the same b; the MLE is
    1 / mean(x - x_min), with standard error b / sqrt(n). Fitting the log-binned histogram
    instead would weight the few far-tail bins as much as the well-filled ones.
    """
    tail = np.asarray(x, float)
    tail = tail[tail >= x_min] - x_min
    if tail.size < 2 or tail.mean() <= 0:
        return np.nan, np.nan, int(tail.size)
    b = 1.0 / tail.mean()
    return b, b / np.sqrt(tail.size), int(tail.size)


def snapshot_forces(run, k, partners="disks", r_range=None):
    """Normal forces of snapshot k's contacts: disk-disk only (partners='disks', the default) or
    with the ring and bump contacts ('all'); with r_range = [lo, hi] only the contacts whose
    disk i lies at lo <= r < hi (r = (r' - R_in) / d_small). Readings of Fig. 21, see
    docs/workflow.md."""
    c = run.contacts
    sl = c.snapshot(k)
    keep = c.is_kind("disk", sl) if partners == "disks" else np.ones(sl.stop - sl.start, bool)
    if r_range is not None:
        p = run.position[k][c.i[sl]]
        r = (np.hypot(p[:, 0], p[:, 1]) - run.r_in) / run.d_small
        keep &= (r >= r_range[0]) & (r < r_range[1])
    return c.fn[sl][keep]


# The tail of Fig. 21 as the paper reads it (paper_checks/claims.yaml, rule force_tail_window):
# the forces above the mean, "a distinct tail for high forces", up to the end of Fig. 21(b)'s
# axis, f/<f> = 20, fitted as a straight line through the drawn points of the semilog plot.
TAIL_WINDOW = (1.0, 20.0)


def tail_fit_log_bins(x, p, lo, hi=None, floor_decades=None, min_points=4):
    """Decay rate k of p(x) ~ exp(-k x) by least squares on ln p over the non-empty bins with
    lo <= x <= hi (hi None: every bin), each bin one point, as a line is laid through the points
    of a semilog plot. floor_decades = n keeps only the bins within n decades below the largest
    density in the window. Returns (k, standard error of k, bins used, largest x used); k is
    NaN when fewer than min_points bins remain."""
    x = np.asarray(x, float)
    p = np.asarray(p, float)
    sel = (x >= lo) & np.isfinite(p) & (p > 0)
    if hi is not None:
        sel &= x <= hi
    if floor_decades is not None and np.any(sel):
        sel &= p >= p[sel].max() * 10.0 ** (-floor_decades)
    n = int(np.count_nonzero(sel))
    if n < min_points:
        return np.nan, np.nan, n, np.nan
    (k, _), cov = np.polyfit(x[sel], np.log(p[sel]), 1, cov=True) if n > 3 else (
        np.polyfit(x[sel], np.log(p[sel]), 1), np.full((2, 2), np.nan))
    return float(-k), float(np.sqrt(cov[0, 0])), n, float(x[sel].max())
