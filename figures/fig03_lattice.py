"""Fig. 3: (a) the triangular lattice fill before compression and (b) the packing after compression, at the start of shear."""
import matplotlib.pyplot as plt
from _common import disks, parse, rings, save, walls_of

studies, options, out = parse(__doc__)
ds = studies["reference"]
walls = walls_of(ds)
fig, axes = plt.subplots(1, 2, figsize=(9, 4.6), constrained_layout=True)
for ax, tag, title in zip(axes, ("0", "1"), ("(a) before compression", "(b) after compression")):
    colours = ["C0" if s == 0 else "C1" for s in ds["species"].values]
    disks(ax, ds[f"scene_x{tag}"].values, ds[f"scene_y{tag}"].values, ds["snap_radius"].values,
          color=colours, edgecolor="k", linewidth=0.1)
    rings(ax, walls, bumps=False)
    if tag == "0":
        R = max(abs(ds["scene_x0"]).max(), abs(ds["scene_y0"]).max()) * 1.05
        ax.set_xlim(-R, R)
        ax.set_ylim(-R, R)
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("x (m)")
save(fig, out)
