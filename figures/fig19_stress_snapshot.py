"""Fig. 19: snapshot of the reference run, each disk coloured by its normal stress (dark low, light high), with force chains."""
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import Normalize
from _common import disks, parse, rings, save, walls_of

studies, options, out = parse(__doc__)
ds = studies["reference"]
p = ds["snap_normal_stress"].values
fig, ax = plt.subplots(figsize=(6.5, 6), constrained_layout=True)
norm = Normalize(0, np.nanpercentile(p, 99) if np.isfinite(p).any() else 1)
col = disks(ax, ds["snap_x"].values, ds["snap_y"].values, ds["snap_radius"].values, color=p, cmap="gray", norm=norm,
            edgecolors="0.3", linewidths=0.3)
fn = ds["chain_fn"].values
strong = fn > fn.mean() if fn.size else fn.astype(bool)
if strong.any():
    from matplotlib.collections import LineCollection
    seg = np.stack([np.column_stack([ds["chain_x0"].values[strong], ds["chain_y0"].values[strong]]),
                    np.column_stack([ds["chain_x1"].values[strong], ds["chain_y1"].values[strong]])], axis=1)
    ax.add_collection(LineCollection(seg, linewidths=2.5 * fn[strong] / fn.max(), colors="C3"))
rings(ax, walls_of(ds), bumps=False)
ax.set_xlabel("x (m)")
ax.set_ylabel("y (m)")
fig.colorbar(col, ax=ax, shrink=0.7, label="normal stress -tr(sigma)/2 (N m$^{-1}$)")
ax.set_title(f"t = {ds['snap_normal_stress'].attrs.get('snapshot_time', 0):.1f} s after shear start; red: contacts with f > <f>", fontsize=9)
save(fig, out)
