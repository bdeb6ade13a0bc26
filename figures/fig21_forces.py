"""Fig. 21: distribution of normalised normal contact forces p(f/<f>), log bins, linear and semilog (the paper's axes: f/<f> up to 20), with exp(-0.6x), exp(-1.05x) and the tail fitted as the checks fit it (f/<f> from 1 to 20)."""
import matplotlib.pyplot as plt
import numpy as np
from _common import _err_of, parse, save, seeds_label

from shearcell_analysis.forces import TAIL_WINDOW, tail_fit_log_bins

studies, options, out = parse(__doc__)
ds = studies["reference"]
x, p = ds["f_bin"].values, ds["force_pdf"].values
lo, hi = TAIL_WINDOW
k, k_err, n, x_last = tail_fit_log_bins(x, p, lo, hi)
fig, axes = plt.subplots(1, 2, figsize=(9, 3.8), constrained_layout=True)
xx = np.linspace(0, hi, 200)
for ax, semilog in zip(axes, (False, True)):
    pe = _err_of(ds, "force_pdf")
    ax.errorbar(x, np.where(p > 0, p, np.nan), yerr=pe, fmt="o", ms=4, capsize=2,
                label=f"simulation ± 1 SE ({seeds_label(ds)})")
    for rate, ls in ((0.6, "--"), (1.05, ":")):
        ax.plot(xx, np.exp(-rate * xx), ls, color="0.4", label=f"exp(-{rate:g} x)")
    if np.isfinite(k):
        # the fitted line through the tail's bins, drawn over the bins it used
        sel = (x >= lo) & (x <= hi) & (p > 0)
        c = np.mean(np.log(p[sel]) + k * x[sel])
        xt = np.linspace(lo, x_last, 100)
        ax.plot(xt, np.exp(c - k * xt), "-", color="C3",
                label=f"fit on [{lo:g}, {hi:g}]: exponent {-k:.2f} ± {k_err:.2f} ({n} bins)")
    if semilog:
        # Fig. 21(b)'s axes: f/<f> from 0 to 20, p from 1e-10 to 1
        ax.set_yscale("log")
        ax.set_xlim(0, hi)
        ax.set_ylim(1e-10, 1)
    ax.set_xlabel("x = f / <f>")
    ax.set_ylabel("p(x)")
    ax.legend(fontsize=7)
save(fig, out)
