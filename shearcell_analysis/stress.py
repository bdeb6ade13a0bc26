"""Per-disk stress tensor sigma = (1/A) sum_c r_c (x) f_c (2-D, N m-1) and force chains."""
import numpy as np



def disk_stress(position, radius, contacts, sl):
    """Stress tensor of every disk in one snapshot: [N, 2, 2] (compression negative).

    r_c = a n from the centre to the contact point; the force on disk i is
    -fn n + ft t with t = (-n_y, n_x). For the partner of a disk-disk contact both r_c and the
    force flip sign, so its term is a_j n (x) (-fn n + ft t) too.
    """
    n_disks = position.shape[0]
    i, j = contacts.i[sl], contacts.j[sl]
    n, fn, ft = contacts.normal[sl], contacts.fn[sl], contacts.ft[sl]
    t = np.stack([-n[:, 1], n[:, 0]], axis=1)
    f = -fn[:, None] * n + ft[:, None] * t
    sigma = np.zeros((n_disks, 2, 2))
    disk = contacts.is_kind("disk", sl)
    for who, use in ((i, np.ones_like(disk)), (j, disk)):
        idx = who[use]
        term = radius[idx, None, None] * n[use][:, :, None] * f[use][:, None, :]
        np.add.at(sigma, idx, term)
    return sigma / (np.pi * radius ** 2)[:, None, None]


def normal_stress(sigma):
    """Mean normal stress -tr(sigma)/2 (positive in compression)."""
    return -0.5 * (sigma[:, 0, 0] + sigma[:, 1, 1])


def chains(position, contacts, sl):
    """Disk-disk contact segments (centre to centre) and their normal forces."""
    disk = contacts.is_kind("disk", sl)
    i, j = contacts.i[sl][disk], contacts.j[sl][disk]
    return position[i], position[j], contacts.fn[sl][disk]
