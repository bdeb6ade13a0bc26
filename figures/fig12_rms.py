"""Fig. 12: rms of the tangential velocity vs r (reference run), with the rms of v_r and s for comparison, on the paper's scale."""
import matplotlib.pyplot as plt
from _common import R_LABEL, _err_of, band, paper_figure, parse, positive, save, seeds_label

studies, options, out = parse(__doc__)
ds = studies["reference"]
semilog = paper_figure("12")["scale"] == "semilog"
fig, ax = plt.subplots(figsize=(5, 3.8), constrained_layout=True)
for var, name in (("vt_rms", "rms v_t"), ("vr_rms", "rms v_r"), ("spin_rms", "rms s")):
    y = ds[var].values
    (line,) = ax.plot(ds["r"], positive(y) if semilog else y, "o-", ms=3, label=name)
    band(ax, ds["r"], y, _err_of(ds, var), semilog, line.get_color())
ax.set_title(f"bands: ± 1 standard error ({seeds_label(ds)})", fontsize=8)
if semilog:
    ax.set_yscale("log")
else:
    ax.set_ylim(bottom=0)
ax.set_xlabel(R_LABEL)
ax.set_ylabel("rms (normalised)")
ax.legend(fontsize=8)
save(fig, out)
