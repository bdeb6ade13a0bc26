"""Per-disk fabric tensor (paper Eq. 9) in each disk's local polar frame, and its orientation.

Disks in the shear zone travel round the cell during revolutions 2-6, so a Cartesian tensor
averaged over snapshots would mix orientations; each snapshot's tensor is taken in the disk's
own (radial, tangential) frame before averaging, which is what "angle against the radial
direction" means for a moving disk.
"""
import numpy as np



def snapshot_fabric(position, contacts_slice, contacts, partners="all"):
    """Sum of n (x) n per disk for one snapshot: (F_rr, F_rt, F_tt), each [N]."""
    n_disks = position.shape[0]
    i = contacts.i[contacts_slice]
    j = contacts.j[contacts_slice]
    n = contacts.normal[contacts_slice]
    out = np.zeros((3, n_disks))
    disk = contacts.is_kind("disk", contacts_slice)
    own = np.ones_like(disk) if partners == "all" else disk
    # every contact counts for disk i; a disk-disk contact also for its partner j (n -> -n,
    # which leaves n (x) n unchanged)
    for who, use in ((i, own), (j, disk)):
        idx = who[use]
        p = position[idx]
        er = p / np.hypot(p[:, 0], p[:, 1])[:, None]
        nr = np.sum(n[use] * er, axis=1)
        nt = er[:, 0] * n[use][:, 1] - er[:, 1] * n[use][:, 0]
        for row, val in enumerate((nr * nr, nr * nt, nt * nt)):
            out[row] += np.bincount(idx, weights=val, minlength=n_disks)
    return out


def mean_fabric(positions, snapshot_ids, contacts, partners="all"):
    """Fabric averaged over the snapshots snapshot_ids: [3, N] (rr, rt, tt)."""
    total = np.zeros((3, positions.shape[1]))
    for k in snapshot_ids:
        total += snapshot_fabric(positions[k], contacts.snapshot(k), contacts, partners)
    return total / max(len(snapshot_ids), 1)


def major_axis_angle(F):
    """Angle (deg, in (-90, 90]) of the major principal axis against the radial direction,
    positive counter-clockwise (towards the tangential direction). NaN where F = 0."""
    rr, rt, tt = F
    theta = np.degrees(0.5 * np.arctan2(2 * rt, rr - tt))
    theta = np.where(theta <= -90, theta + 180, theta)
    return np.where(rr + tt > 0, theta, np.nan)


def angle_histograms(angle, r, rings, bins):
    """Density histograms of the angles of the disks whose mean r lies in each ring."""
    edges = np.linspace(-90, 90, bins + 1)
    hist = np.full((len(rings), bins), np.nan)
    counts = np.zeros(len(rings), dtype=int)
    good = np.isfinite(angle)
    for k, (lo, hi) in enumerate(rings):
        m = good & (r >= lo) & (r < hi)
        counts[k] = m.sum()
        if counts[k]:
            hist[k], _ = np.histogram(angle[m], bins=edges, density=True)
    return edges, hist, counts
