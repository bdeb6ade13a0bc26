"""Fig. 20: polar histograms of the fabric tensor's major-axis angle against the radial direction in three rings (a-c) and (d) the innermost ring with reversed rotation."""
import matplotlib.pyplot as plt
import numpy as np
from _common import parse, save, seeds_label

studies, options, out = parse(__doc__)
ref, rev = studies["reference"], studies.get("reversed")
panels = [(ref, k, f"({'abc'[k]}) r in [{ref['ring_bounds'].values[k][0]:g}, {ref['ring_bounds'].values[k][1]:g}]")
          for k in range(ref.sizes["ring"])]
if rev is not None:
    panels.append((rev, 0, "(d) reversed rotation, innermost ring"))
fig, axes = plt.subplots(1, len(panels), figsize=(3.2 * len(panels), 3.4), subplot_kw={"projection": "polar"},
                         constrained_layout=True)
for ax, (ds, k, title) in zip(np.atleast_1d(axes), panels):
    th = np.radians(ds["angle"].values)
    width = np.radians(np.diff(ds["angle"].values).mean())
    h = np.nan_to_num(ds["fabric_angle_hist"].isel(ring=k).values)
    e = np.nan_to_num(ds["fabric_angle_hist_err"].isel(ring=k).values) if "fabric_angle_hist_err" in ds else None
    # an axis at angle a is the same axis at a + 180 deg: draw both halves
    ax.bar(np.concatenate([th, th + np.pi]), np.concatenate([h, h]), width=width, color="C0", edgecolor="k", lw=0.3,
           yerr=None if e is None else np.concatenate([e, e]), error_kw={"lw": 0.6, "ecolor": "C3"})
    ax.set_title(f"{title}\n(bars ± 1 SE, {seeds_label(ds)})", fontsize=8)
    ax.set_yticklabels([])
save(fig, out)
