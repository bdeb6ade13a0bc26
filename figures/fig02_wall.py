"""Fig. 2: surface of the rings, a smooth cylinder overlapped by glued bumps, with a disk of each species to scale."""
import matplotlib.pyplot as plt
import numpy as np
from _common import config_of, disks, parse, save, walls_of

studies, options, out = parse(__doc__)
ds = studies["reference"]
walls, cfg = walls_of(ds), config_of(ds)
fig, axes = plt.subplots(1, 2, figsize=(8, 3.5), constrained_layout=True)
for ax, name in zip(axes, ("inner", "outer")):
    w = walls[name]
    R, br = w["radius"], w.get("bump_radius", 0.0)
    nb = int(w.get("bump_count") or round(2 * np.pi * R / w.get("bump_spacing", 0.005)))
    th = np.arange(nb) * 2 * np.pi / max(nb, 1)
    rc = R + w.get("bump_offset", 0.0)
    near = np.abs(np.angle(np.exp(1j * (th - np.pi / 2)))) < 0.04 / R * 2
    t = np.linspace(np.pi / 2 - 0.05 / R * 2, np.pi / 2 + 0.05 / R * 2, 200)
    ax.plot(R * np.cos(t), R * np.sin(t), "k-", lw=1)
    if br > 0:
        disks(ax, rc * np.cos(th[near]), rc * np.sin(th[near]), np.full(near.sum(), br), color="0.3")
    sign = 1 if name == "inner" else -1
    for k, s in enumerate(cfg.get("species", [])):
        a = s["diameter"] / 2
        disks(ax, [(-0.006 + 0.012 * k)], [R + sign * (a + br)], [a], color="none", edgecolor="C0")
    ax.set_xlim(-0.02, 0.02)
    ax.set_ylim(R - 0.015, R + 0.015)
    ax.set_aspect("equal")
    ax.set_title(f"{name} ring: bumps of radius {br*1e3:g} mm every {w.get('bump_spacing', 0)*1e3:g} mm ({nb} bumps)", fontsize=8)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
save(fig, out)
