"""The state of a packing from its positions alone: is it jammed?

A packing of frictional disks below jamming has no load-bearing network: most disks touch
nothing or one neighbour, the overlaps (hence the forces k_n delta) are at rounding level and
the rings feel no pressure. Above jamming nearly every disk is held by >= 2 contacts, the
overlaps are a finite fraction of a diameter and the pressure grows with phi - phi_J. The
paper's Fig. 19 (force chains) and the blocking it reports at phi = 0.834 are statements about
which side of jamming its packings sit; this module measures which side ours do.

Everything is computed from geometry (overlaps), never from the kernel's recorded forces, so it
works for the compressed state (/scene/compressed_position), for which no contacts are written.
With positions of a snapshot that has recorded contacts it gives the same contact set (tested).

- contacts: disk-disk overlaps, disk-ring overlaps (smooth ring) and disk-bump overlaps;
- Z: contacts per disk (a disk-disk contact counts for both disks, a ring or bump contact for
  the disk), the isostatic values being 3 (frictional) and 4 (frictionless disks);
- rattlers: disks that cannot carry load, removed recursively while they have fewer than 2
  contacts (a frictional disk needs two to be held in place); load_fraction = 1 - rattlers;
- ring load: the sum of the normal forces k_n delta the disks exert on a ring and its bumps,
  per unit length of the ring (N/m): the 2-D pressure on it.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

BANDS = ((0.0, 4.0), (4.0, 8.0), (8.0, 14.0), (14.0, 1e9))   # in r = (r' - R_in) / d_small


def bump_centres(wall, ring_angle=0.0):
    """Centres [B, 2] of a ring's bumps at ring angle `ring_angle` (rad)."""
    ang = np.asarray(wall.get("bump_angle0", []), float) + ring_angle
    rb = float(wall["radius"]) + float(wall.get("bump_offset", 0.0))
    return rb * np.column_stack([np.cos(ang), np.sin(ang)])


def ring_overlaps(pos, radius, wall, inner, ring_angle=0.0):
    """(disk index, overlap) of every disk touching the ring's smooth part or one of its bumps."""
    r = np.hypot(pos[:, 0], pos[:, 1])
    R = float(wall["radius"])
    delta = (R + radius - r) if inner else (r + radius - R)
    disks, overlaps = [np.flatnonzero(delta > 0)], [delta[delta > 0]]
    b = float(wall.get("bump_radius", 0.0))
    centres = bump_centres(wall, ring_angle)
    if b > 0 and len(centres):
        tree = cKDTree(centres)
        for d, js in enumerate(tree.query_ball_point(pos, float(radius.max()) + b)):
            if js:
                dist = np.hypot(*(pos[d] - centres[js]).T)
                ov = radius[d] + b - dist
                hit = ov > 0
                disks.append(np.full(int(hit.sum()), d))
                overlaps.append(ov[hit])
    return np.concatenate(disks).astype(int), np.concatenate(overlaps)


def disk_overlaps(pos, radius):
    """Pairs [P, 2] of overlapping disks and their overlaps [P]."""
    tree = cKDTree(pos)
    pairs = tree.query_pairs(2 * float(radius.max()), output_type="ndarray")
    if len(pairs) == 0:
        return np.zeros((0, 2), int), np.zeros(0)
    dist = np.hypot(*(pos[pairs[:, 0]] - pos[pairs[:, 1]]).T)
    ov = radius[pairs[:, 0]] + radius[pairs[:, 1]] - dist
    hit = ov > 0
    return pairs[hit], ov[hit]


def backbone(n, pairs, wall_contacts, min_contacts=2):
    """(rattler [n] bool, z [n]): the disks left with fewer than min_contacts when such disks are
    removed round after round, and each remaining disk's contacts with the remaining disks and
    the walls (0 for a rattler): the contacts that can carry load."""
    alive = np.ones(n, bool)
    while True:
        keep = alive[pairs[:, 0]] & alive[pairs[:, 1]] if len(pairs) else np.zeros(0, bool)
        z = np.bincount(pairs[keep].ravel(), minlength=n) + wall_contacts
        dead = alive & (z < min_contacts)
        if not dead.any():
            return ~alive, np.where(alive, z, 0)
        alive &= ~dead


def rattlers(n, pairs, wall_contacts, min_contacts=2):
    """Boolean [n]: disks left with fewer than min_contacts after recursive removal."""
    return backbone(n, pairs, wall_contacts, min_contacts)[0]


def state(pos, radius, walls, k_n, d_small, ring_angles=(0.0, 0.0), outside=None):
    """The packing state of one configuration (dict of numbers; see the module docstring).

    walls: {"inner": {...}, "outer": {...}} with radius, bump_radius, bump_offset, bump_angle0
    (the run file's /walls); ring_angles: the inner and outer ring's angle at this snapshot;
    outside: r (in d_small from the inner ring) from which the `outside_*` numbers are taken
    (the disks outside the shear zone), None for none. Rattlers are found over the whole
    packing either way: a disk outside is held only if its network is."""
    pos = np.asarray(pos, float)
    radius = np.asarray(radius, float)
    n = len(radius)
    pairs, ov = disk_overlaps(pos, radius)
    z_disk = np.bincount(pairs.ravel(), minlength=n) if len(pairs) else np.zeros(n, int)
    z_wall = np.zeros(n, int)
    out = {}
    for name, inner, angle in (("inner", True, ring_angles[0]), ("outer", False, ring_angles[1])):
        d, o = ring_overlaps(pos, radius, walls[name], inner, angle)
        z_wall += np.bincount(d, minlength=n)
        out[f"load_{name}"] = float(k_n * o.sum() / (2 * np.pi * float(walls[name]["radius"])))
        out[f"contacts_{name}"] = int(len(d))
    z = z_disk + z_wall
    rat, z_load = backbone(n, pairs, z_wall)
    r = (np.hypot(pos[:, 0], pos[:, 1]) - float(walls["inner"]["radius"])) / d_small
    out.update({
        "disks": n,
        "Z": float(z.mean()),
        "Z_backbone": float(z_load[~rat].mean()) if (~rat).any() else 0.0,
        "no_contact_fraction": float((z == 0).mean()),
        "load_fraction": float(1.0 - rat.mean()),
        "overlap_mean": float(ov.mean() / d_small) if len(ov) else 0.0,
        "overlap_max": float(ov.max() / d_small) if len(ov) else 0.0,
        "band_Z": [float(z[(r >= a) & (r < b)].mean()) if ((r >= a) & (r < b)).any() else np.nan for a, b in BANDS],
        "band_load_fraction": [float(1.0 - rat[(r >= a) & (r < b)].mean()) if ((r >= a) & (r < b)).any() else np.nan
                               for a, b in BANDS],
    })
    if outside is not None:
        out.update(_region(r >= float(outside), z, z_load, rat, "outside"))
    return out


def _region(sel, z, z_load, rat, name):
    held = sel & ~rat
    return {f"{name}_disks": int(sel.sum()),
            f"{name}_Z": float(z[sel].mean()) if sel.any() else 0.0,
            f"{name}_load_fraction": float(held.sum() / sel.sum()) if sel.any() else 0.0,
            f"{name}_Z_backbone": float(z_load[held].mean()) if held.any() else 0.0}


STATE_VARS = {
    # name: (units, long_name)
    "Z": ("1", "contacts per disk (disk-disk counted for both disks, ring and bump contacts for the disk)"),
    "Z_backbone": ("1", "contacts per load-bearing disk, with load-bearing disks and the walls"),
    "no_contact_fraction": ("1", "fraction of disks touching nothing"),
    "load_fraction": ("1", "fraction of disks carrying load (not rattlers: >= 2 contacts after recursive removal)"),
    "overlap_mean": ("1", "mean disk-disk overlap / d_small"),
    "overlap_max": ("1", "largest disk-disk overlap / d_small"),
    "load_inner": ("N m-1", "sum of k_n delta of the disks on the inner ring and its bumps, per unit ring length"),
    "load_outer": ("N m-1", "sum of k_n delta of the disks on the outer ring and its bumps, per unit ring length"),
}
