"""Figs. 13 and 14 differ only in the y scale: the distributions of v_t, v_r, s at r = 1, 4, 10."""
import matplotlib.pyplot as plt
import numpy as np
from _common import _err_of, band, save, seeds_label

# "bimodal with peaks at v_t = 0 and about 0.6" next to the wheel (paper, Sec. IV C)
EXPERIMENT_VT_PEAKS_R1 = (0.0, 0.6)


def pdf_figure(ds, stem, semilog):
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.6), constrained_layout=True)
    for ax, (var, dim, name) in zip(axes, (("pdf_vt", "bin_vt", "v_t"), ("pdf_vr", "bin_vr", "v_r"),
                                           ("pdf_spin", "bin_spin", "s"))):
        for rv in ds["r_pdf"].values:
            y = ds[var].sel(r_pdf=rv).values
            (line,) = ax.plot(ds[dim], np.where(y > 0, y, np.nan) if semilog else y, "-", label=f"r = {rv:g}")
            band(ax, ds[dim], y, _err_of(ds, var, {"r_pdf": rv}), semilog, line.get_color())
        if var == "pdf_vt":
            # the only experimental numbers of these figures, from the text (Sec. IV C)
            for k, x in enumerate(EXPERIMENT_VT_PEAKS_R1):
                ax.axvline(x, color="0.5", ls=":", lw=1, label="experiment r = 1: peaks (text)" if k == 0 else None)
        if semilog:
            ax.set_yscale("log")
        ax.set_xlabel(name)
        ax.set_ylabel(f"p({name})")
        ax.set_title(f"bands: ± 1 SE ({seeds_label(ds)})", fontsize=8)
        ax.legend(fontsize=8)
    save(fig, stem)
