"""Per-disk fabric tensor (paper Eq. 9) in each disk's local polar frame, and its orientation.

Disks in the shear zone travel round the cell during revolutions 2-6, so a Cartesian tensor
averaged over snapshots would mix orientations; each snapshot's tensor is taken in the disk's
own (radial, tangential) frame before averaging, which is what "angle against the radial
direction" means for a moving disk.
"""
import numpy as np


def snapshot_tensor(position, contacts_slice, contacts, partners="all", weight="none"):
    """Sum of n (x) n per disk for one snapshot, (F_rr, F_rt, F_tt), each [N]; each contact
    weighted by |f_n| when weight == 'force'. Every contact counts for its disk i; a disk-disk
    contact also for its partner j (n -> -n leaves n (x) n unchanged)."""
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


def mean_fabric(positions, snapshot_ids, contacts, partners="all"):
    """Fabric averaged over the snapshots snapshot_ids: [3, N] (rr, rt, tt)."""
    total = np.zeros((3, positions.shape[1]))
    for k in snapshot_ids:
        total += snapshot_tensor(positions[k], contacts.snapshot(k), contacts, partners)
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


# ---- the analysis bins of Fig. 20 (paper_checks/claims.yaml, rule fabric_bins) ---------------
# The reduction stores each ring's histogram on STORAGE_WIDTH bins. The checks and the figure
# read it on wider bins centred on the paper's preferred angles 90, -30 and +30 degrees: a width
# that is a multiple of 10 degrees and divides their 60-degree spacing (so that a lower bin lies
# between two preferred ones), the narrowest whose expected count per bin, for one seed's disks
# spread evenly, reaches MIN_EXPECTED: then one seed's Poisson noise in a bin (1/sqrt(100) =
# 10 %) stays below the prominence a peak must have (10 % of the histogram's range).

STORAGE_WIDTH = 5.0
CANDIDATE_WIDTHS = (10.0, 20.0, 30.0)
MIN_EXPECTED = 100.0


def rule_bin_width(samples_per_seed, candidates=CANDIDATE_WIDTHS, min_expected=MIN_EXPECTED):
    """The narrowest candidate width (deg) at which samples_per_seed angles spread evenly over
    180 degrees put at least min_expected in each bin; the widest candidate if none does."""
    for w in sorted(candidates):
        if samples_per_seed * w / 180.0 >= min_expected:
            return float(w)
    return float(max(candidates))


def regroup(centres, density, width):
    """A density histogram on equal bins (centres in (-90, 90], axis angles) regrouped onto bins
    of `width` degrees centred on 90 - k width: (centres, mean density of the old bins in each).
    Each new bin must hold whole old bins; raises ValueError otherwise. A width equal to the
    old bins' returns the histogram as it is (the storage grid, not centred on 90)."""
    centres = np.asarray(centres, float)
    density = np.asarray(density, float)
    if centres.size < 2:
        raise ValueError("a histogram needs at least two bins")
    old = float(np.median(np.diff(centres)))
    if abs(width - old) < 1e-9:
        return centres, density
    ratio = width / old
    n_new = 180.0 / width
    first = 90.0 - width / 2.0          # lower edge of the bin centred on 90 (folded)
    pos = ((centres - first) % 180.0) / old      # old bin centre in units of old bins past `first`
    if abs(ratio - round(ratio)) > 1e-6 or abs(n_new - round(n_new)) > 1e-6 \
            or np.any(np.abs(pos - 0.5 - np.round(pos - 0.5)) > 1e-6):
        raise ValueError(f"bins of {old:g} deg starting at {centres[0]:g} cannot be regrouped into {width:g} deg "
                         "bins centred on 90 deg")
    k = np.floor(pos / round(ratio)).astype(int)
    n_new = int(round(n_new))
    out = np.array([density[k == j].mean() for j in range(n_new)])
    new_c = (90.0 + np.arange(n_new) * width + 90.0) % 180.0 - 90.0
    new_c = np.where(new_c <= -90.0, new_c + 180.0, new_c)
    order = np.argsort(new_c)
    return new_c[order], out[order]
