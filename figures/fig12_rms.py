"""Fig. 12: rms of the tangential velocity vs r (reference run), with the rms of v_r and s for comparison."""
import matplotlib.pyplot as plt
from _common import R_LABEL, _err_of, band, parse, positive, save, seeds_label

studies, options, out = parse(__doc__)
ds = studies["reference"]
fig, ax = plt.subplots(figsize=(5, 3.8), constrained_layout=True)
for var, name in (("vt_rms", "rms v_t"), ("vr_rms", "rms v_r"), ("spin_rms", "rms s")):
    (line,) = ax.plot(ds["r"], positive(ds[var].values), "o-", ms=3, label=name)
    band(ax, ds["r"], ds[var].values, _err_of(ds, var), True, line.get_color())
ax.set_title(f"bands: ± 1 standard error ({seeds_label(ds)})", fontsize=8)
ax.set_yscale("log")
ax.set_xlabel(R_LABEL)
ax.set_ylabel("rms (normalised)")
ax.legend(fontsize=8)
save(fig, out)
