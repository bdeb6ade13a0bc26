"""Radial profiles: mean and rms in n' windows of width Delta r, block means, distributions."""
import numpy as np


def profile_positions(r_in, r_out, d_small, count, width):
    """Window centres (normalised r): evenly spread so every window lies inside the gap."""
    lo, hi = r_in + width / 2, r_out - width / 2
    return (np.linspace(lo, hi, count) - r_in) / d_small


def window_stats(r, values, centres, half_width):
    """Mean, rms and sample count of each array in values in windows |r - c| <= half_width.

    r and each value array are flattened samples (one per disk and snapshot); every sample
    counts once, as the paper averages over disks and snapshots alike.
    """
    r = np.ravel(r)
    order = np.argsort(r, kind="stable")
    rs = r[order]
    lo = np.searchsorted(rs, centres - half_width, side="left")
    hi = np.searchsorted(rs, centres + half_width, side="right")
    count = hi - lo
    means, rmss = [], []
    for v in values:
        vs = np.ravel(v)[order]
        m = np.full(centres.shape, np.nan)
        s = np.full(centres.shape, np.nan)
        for k, (a, b) in enumerate(zip(lo, hi)):
            if b > a:
                seg = vs[a:b]
                m[k] = seg.mean()
                s[k] = np.sqrt(np.mean((seg - m[k]) ** 2))
        means.append(m)
        rmss.append(s)
    return means, rmss, count


def block_means(r, v, centres, half_width, blocks):
    """Mean profile per contiguous block of snapshots (first axis of r and v): [blocks, n']."""
    out = np.full((blocks, centres.size), np.nan)
    bounds = np.linspace(0, r.shape[0], blocks + 1).round().astype(int)
    for b in range(blocks):
        a, e = bounds[b], bounds[b + 1]
        if e > a:
            (m,), _, _ = window_stats(r[a:e], [v[a:e]], centres, half_width)
            out[b] = m
    return out, bounds


def block_error(block_profiles):
    """Standard error of the mean from block means (NaN where fewer than two blocks count)."""
    good = np.isfinite(block_profiles)
    n = good.sum(axis=0)
    x = np.where(good, block_profiles, 0.0)
    mean = x.sum(axis=0) / np.maximum(n, 1)
    var = np.where(good, (x - mean) ** 2, 0.0).sum(axis=0) / np.maximum(n - 1, 1)
    return np.where(n > 1, np.sqrt(var / np.maximum(n, 1)), np.nan)


def ring_pdfs(r, values, centres, width, bins):
    """Densities of each value array in rings |r - c| <= width/2; shared edges per variable.

    Returns, per variable, (edges [bins+1], density [len(centres), bins]) and the counts.
    """
    r = np.ravel(r)
    masks = [np.abs(r - c) <= width / 2 for c in centres]
    counts = np.array([m.sum() for m in masks])
    out = []
    for v in values:
        v = np.ravel(v)
        pooled = v[np.any(masks, axis=0)] if masks else v[:0]
        if pooled.size and np.ptp(pooled) > 0:
            edges = np.linspace(pooled.min(), pooled.max(), bins + 1)
        else:
            mid = float(pooled[0]) if pooled.size else 0.0
            edges = np.linspace(mid - 1, mid + 1, bins + 1)
        dens = np.full((len(centres), bins), np.nan)
        for k, m in enumerate(masks):
            if m.any():
                dens[k], _ = np.histogram(v[m], bins=edges, density=True)
        out.append((edges, dens))
    return out, counts
