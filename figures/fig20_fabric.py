"""Fig. 20: polar histograms of the fabric tensor's major-axis angle against the radial direction in three rings (a-c) and (d) the innermost ring with reversed rotation, on the bins the checks read (a width fixed by the expected count per bin)."""
import matplotlib.pyplot as plt
import numpy as np
from _common import parse, save, seeds_label

from shearcell_analysis.fabric import regroup, rule_bin_width


def per_seed(ds, ring):
    """Disks of one seed in the ring: the study's fabric_count is summed over its seeds."""
    seeds = int(ds["seed_count"].values) if "seed_count" in ds and ds["seed_count"].ndim == 0 else 1
    return float(ds["fabric_count"].values[ring]) / seeds


studies, options, out = parse(__doc__)
ref, rev = studies["reference"], studies.get("reversed")
panels = [(ref, k, f"({'abc'[k]}) r in [{ref['ring_bounds'].values[k][0]:g}, {ref['ring_bounds'].values[k][1]:g}]")
          for k in range(ref.sizes["ring"])]
if rev is not None:
    panels.append((rev, 0, "(d) reversed rotation, innermost ring"))
fig, axes = plt.subplots(1, len(panels), figsize=(3.2 * len(panels), 3.6), subplot_kw={"projection": "polar"},
                         constrained_layout=True)
for ax, (ds, k, title) in zip(np.atleast_1d(axes), panels):
    w = rule_bin_width(per_seed(ds, k)) if "fabric_count" in ds else float(np.diff(ds["angle"].values).mean())
    ang = ds["angle"].values
    centres, h = regroup(ang, np.nan_to_num(ds["fabric_angle_hist"].isel(ring=k).values), w)
    e = None
    if "fabric_angle_hist_err" in ds:
        n = round(w / float(np.diff(ang).mean()))
        _, v = regroup(ang, np.nan_to_num(ds["fabric_angle_hist_err"].isel(ring=k).values) ** 2, w)
        e = np.sqrt(v / n)
    th = np.radians(centres)
    # an axis at angle a is the same axis at a + 180 deg: draw both halves
    ax.bar(np.concatenate([th, th + np.pi]), np.concatenate([h, h]), width=np.radians(w), color="C0",
           edgecolor="k", lw=0.3, yerr=None if e is None else np.concatenate([e, e]),
           error_kw={"lw": 0.6, "ecolor": "C3"})
    ax.set_title(f"{title}\n({w:g}° bins, ± 1 SE, {seeds_label(ds)})", fontsize=8)
    ax.set_yticklabels([])
save(fig, out)
