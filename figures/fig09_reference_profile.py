"""Fig. 9: v_t(r) of the reference run (mu_bottom = 2e-5), linear and semilog, with the block-average standard error."""
import matplotlib.pyplot as plt
from _common import R_LABEL, label, parse, positive, save

studies, options, out = parse(__doc__)
ds = studies["reference"]
fig, axes = plt.subplots(1, 2, figsize=(9, 3.8), constrained_layout=True)
for ax, semilog in zip(axes, (False, True)):
    y, e = ds["vt_mean"].values, ds["vt_mean_err"].values
    ax.errorbar(ds["r"], positive(y) if semilog else y, yerr=e, fmt="o-", ms=3, capsize=2)
    if semilog:
        ax.set_yscale("log")
    ax.set_xlabel(R_LABEL)
    ax.set_ylabel(label(ds["vt_mean"]))
save(fig, out)
