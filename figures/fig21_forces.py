"""Fig. 21: distribution of normalised normal contact forces p(f/<f>), log bins, linear and semilog, with exp(-0.6x) and exp(-1.05x) and the fitted tail."""
import matplotlib.pyplot as plt
import numpy as np
from _common import _err_of, contract, parse, save, seeds_label

studies, options, out = parse(__doc__)
ds = studies["reference"]
x, p = ds["f_bin"].values, ds["force_pdf"].values
b = e = np.nan          # no fit line when the tail had too few samples (exponent NaN)
if np.isfinite(ds["force_pdf"].attrs.get("tail_exponent", np.nan)):
    k, e = contract.tail_decay_rate(ds["force_pdf"], "reference.nc force_pdf")   # refuses a flipped sign
    b = -k
x0 = ds["force_pdf"].attrs.get("tail_from", 1.0)
fig, axes = plt.subplots(1, 2, figsize=(9, 3.8), constrained_layout=True)
xx = np.linspace(0, np.nanmax(x[p > 0]) if (p > 0).any() else 5, 200)
for ax, semilog in zip(axes, (False, True)):
    pe = _err_of(ds, "force_pdf")
    ax.errorbar(x, np.where(p > 0, p, np.nan), yerr=pe, fmt="o", ms=4, capsize=2,
                label=f"simulation ± 1 SE ({seeds_label(ds)})")
    for k, ls in ((0.6, "--"), (1.05, ":")):
        ax.plot(xx, np.exp(-k * xx), ls, color="0.4", label=f"exp(-{k:g} x)")
    tail = xx >= x0
    scale = np.interp(x0, x[p > 0], p[p > 0]) if (p > 0).sum() > 1 else 1.0
    if np.isfinite(b):
        ax.plot(xx[tail], scale * np.exp(b * (xx[tail] - x0)), "-", color="C3", label=f"fit: exponent {b:.2f} ± {e:.2f}")
    if semilog:
        ax.set_yscale("log")
    ax.set_xlabel("x = f / <f>")
    ax.set_ylabel("p(x)")
    ax.legend(fontsize=7)
save(fig, out)
