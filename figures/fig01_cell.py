"""Fig. 1: the shear cell, drawn from the reference run's geometry (rings, bumps, sense of rotation)."""
import matplotlib.pyplot as plt
import numpy as np
from _common import config_of, parse, rings, save, walls_of

studies, options, out = parse(__doc__)
ds = studies["reference"]
walls, cfg = walls_of(ds), config_of(ds)
fig, ax = plt.subplots(figsize=(5, 5), constrained_layout=True)
rings(ax, walls, bumps=False)
r_in, r_out = walls["inner"]["radius"], walls["outer"]["radius"]
ax.fill_between(np.linspace(-r_in, r_in, 200), -np.sqrt(np.maximum(r_in**2 - np.linspace(-r_in, r_in, 200)**2, 0)),
                np.sqrt(np.maximum(r_in**2 - np.linspace(-r_in, r_in, 200)**2, 0)), color="0.85")
ax.annotate("", xy=(0.7 * r_in * np.cos(1.2), 0.7 * r_in * np.sin(1.2)), xytext=(0.7 * r_in, 0),
            arrowprops=dict(arrowstyle="->", connectionstyle="arc3,rad=0.4"))
ax.text(0, 0, f"inner ring\nR = {r_in:g} m\n$\\omega$ = {walls['inner']['omega']:g} s$^{{-1}}$", ha="center", va="center", fontsize=8)
ax.text(0, -(r_in + r_out) / 2, "granular disks", ha="center", fontsize=8)
ax.text(0, -r_out * 0.97, f"outer ring R = {r_out:g} m", ha="center", va="bottom", fontsize=8)
sp = cfg.get("species", [])
ax.set_title("shear cell: " + ", ".join(f"{s.get('name', '')} d = {s['diameter']*1e3:.2f} mm" for s in sp), fontsize=9)
ax.set_axis_off()
save(fig, out)
