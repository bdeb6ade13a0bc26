"""Fig. 17: volume fraction phi(r) from the disk area inside each radial ring, with a running average (reference run)."""
import matplotlib.pyplot as plt
from _common import R_LABEL, _err_of, band, parse, save, seeds_label

studies, options, out = parse(__doc__)
ds = studies["reference"]
fig, ax = plt.subplots(figsize=(5, 3.8), constrained_layout=True)
ax.plot(ds["r_phi"], ds["phi"], "-", lw=0.6, color="0.6", label="phi (bins of %g)" % ds["r_phi"].attrs.get("bin_width", 0))
ax.plot(ds["r_phi"], ds["phi_running"], "-", color="C0", label=f"running average ± 1 SE ({seeds_label(ds)})")
band(ax, ds["r_phi"], ds["phi_running"].values, _err_of(ds, "phi_running"), color="C0")
ax.set_xlabel(R_LABEL)
ax.set_ylabel("volume fraction phi")
ax.legend(fontsize=8)
save(fig, out)
