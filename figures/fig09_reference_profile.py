"""Fig. 9: v_t(r) of the reference run (mu_bottom = 2e-5), linear and semilog, with its standard error (bars: seed spread and time blocks)."""
import matplotlib.pyplot as plt
from _common import R_LABEL, label, parse, positive, save, seeds_label

studies, options, out = parse(__doc__)
ds = studies["reference"]
fig, axes = plt.subplots(1, 2, figsize=(9, 3.8), constrained_layout=True)
for ax, semilog in zip(axes, (False, True)):
    y, e = ds["vt_mean"].values, ds["vt_mean_err"].values
    ax.errorbar(ds["r"], positive(y) if semilog else y, yerr=e, fmt="o-", ms=3, capsize=2,
                label=f"revolution 2, mean ± 1 SE ({seeds_label(ds)})")
    if semilog and "vt_mean_far" in ds:
        yf = ds["vt_mean_far"].values
        ef = ds["vt_mean_far_err"].values if "vt_mean_far_err" in ds else None
        ax.errorbar(ds["r"], positive(yf), yerr=ef, fmt="s-", ms=2.5, capsize=2, lw=0.8,
                    label=f"all revolutions after the first ({ds['vt_mean_far'].attrs.get('snapshots', '?')} snapshots)")
    ax.legend(fontsize=7)
    if semilog:
        ax.set_yscale("log")
    ax.set_xlabel(R_LABEL)
    ax.set_ylabel(label(ds["vt_mean"]))
save(fig, out)
