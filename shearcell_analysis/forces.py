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
