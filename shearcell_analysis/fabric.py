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


# ---- readings of Fig. 20 (reduce.fabric_reading; docs/workflow.md "Readings") ---------------
# time_mean_tensor: the paper's text (the per-disk tensor averaged over the 1500 snapshots, then
#   its major axis; one angle per disk): angle_histograms(major_axis_angle(mean_fabric(...))).
# snapshot_axes: the major axis of each snapshot's per-disk tensor, histogrammed over every disk
#   and snapshot (the disk's ring at that snapshot).
# contact_normals: the orientation of each contact normal itself (not a per-disk tensor), in the
#   radial frame at the contact point, histogrammed over every contact and snapshot.
# fabric_weight = force weights each contact's n (x) n (or normal) by its |f_n|: the stress-like
#   tensor the paper says behaves "qualitatively the same".

FABRIC_READINGS = ("time_mean_tensor", "snapshot_axes", "contact_normals")


def snapshot_tensor(position, contacts_slice, contacts, partners="all", weight="none"):
    """As snapshot_fabric, each contact weighted by |f_n| when weight == 'force'."""
    n_disks = position.shape[0]
    i, j = contacts.i[contacts_slice], contacts.j[contacts_slice]
    n = contacts.normal[contacts_slice]
    w = contacts.fn[contacts_slice] if weight == "force" else np.ones(len(i))
    out = np.zeros((3, n_disks))
    disk = contacts.is_kind("disk", contacts_slice)
    own = np.ones_like(disk) if partners == "all" else disk
    for who, use in ((i, own), (j, disk)):
        idx = who[use]
        p = position[idx]
        er = p / np.hypot(p[:, 0], p[:, 1])[:, None]
        nr = np.sum(n[use] * er, axis=1)
        nt = er[:, 0] * n[use][:, 1] - er[:, 1] * n[use][:, 0]
        for row, val in enumerate((nr * nr, nr * nt, nt * nt)):
            out[row] += np.bincount(idx, weights=w[use] * val, minlength=n_disks)
    return out


def _folded(theta):
    """Axis angle (deg) folded into (-90, 90]."""
    theta = (np.asarray(theta, float) + 90.0) % 180.0 - 90.0
    return np.where(theta <= -90, theta + 180, theta)


def contact_normal_angles(position, contacts_slice, contacts, partners="all"):
    """Angle (deg, (-90, 90]) of every contact normal against the radial direction at the
    contact point, counter-clockwise positive; and that point's radius (m) and |f_n|."""
    i, j = contacts.i[contacts_slice], contacts.j[contacts_slice]
    n = contacts.normal[contacts_slice]
    fn = contacts.fn[contacts_slice]
    disk = contacts.is_kind("disk", contacts_slice)
    use = np.ones_like(disk) if partners == "all" else disk
    pi = position[i[use]]
    # a disk-disk contact sits between the two centres; a wall contact at disk i (its radius is
    # not needed for the direction: the radial direction there is that of disk i's centre)
    pj = np.where(disk[use][:, None], position[np.where(disk, j, i)[use]], pi)
    p = 0.5 * (pi + pj)
    rr = np.hypot(p[:, 0], p[:, 1])
    er = p / rr[:, None]
    nn = n[use]
    nr = np.sum(nn * er, axis=1)
    nt = er[:, 0] * nn[:, 1] - er[:, 1] * nn[:, 0]
    return _folded(np.degrees(np.arctan2(nt, nr))), rr, fn[use]


def reading_histograms(positions, snapshot_ids, contacts, r_in, d_small, rings, bins,
                       reading="time_mean_tensor", partners="all", weight="none"):
    """Angle histograms (density, [ring, bin]) of Fig. 20 under one reading, with the number of
    samples in each ring (disks, disk-snapshots or contacts) and the bin edges."""
    if reading not in FABRIC_READINGS:
        raise ValueError(f"fabric reading {reading!r} is not one of {FABRIC_READINGS}")
    edges = np.linspace(-90, 90, bins + 1)
    if reading == "time_mean_tensor":
        total = np.zeros((3, positions.shape[1]))
        for k in snapshot_ids:
            total += snapshot_tensor(positions[k], contacts.snapshot(k), contacts, partners, weight)
        F = total / max(len(snapshot_ids), 1)
        rbar = (np.hypot(positions[snapshot_ids, :, 0], positions[snapshot_ids, :, 1]).mean(0) - r_in) / d_small
        return angle_histograms(major_axis_angle(F), rbar, rings, bins)
    counts = np.zeros((len(rings), bins))
    samples = np.zeros(len(rings), dtype=int)
    for k in snapshot_ids:
        sl = contacts.snapshot(k)
        if reading == "snapshot_axes":
            ang = major_axis_angle(snapshot_tensor(positions[k], sl, contacts, partners, weight))
            r = (np.hypot(positions[k, :, 0], positions[k, :, 1]) - r_in) / d_small
            w = None
        else:
            ang, rr, fn = contact_normal_angles(positions[k], sl, contacts, partners)
            r = (rr - r_in) / d_small
            w = fn if weight == "force" else None
        good = np.isfinite(ang)
        for m, (lo, hi) in enumerate(rings):
            sel = good & (r >= lo) & (r < hi)
            counts[m] += np.histogram(ang[sel], bins=edges, weights=None if w is None else w[sel])[0]
            samples[m] += int(sel.sum())
    n = counts.sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        hist = np.where(n[:, None] > 0, counts / (n[:, None] * np.diff(edges)[None, :]), np.nan)
    return edges, hist, samples
