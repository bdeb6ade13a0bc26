"""Fig. 12: rms of the tangential velocity vs r (reference run), with the rms of v_r and s for comparison."""
import matplotlib.pyplot as plt
from _common import R_LABEL, parse, positive, save

studies, options, out = parse(__doc__)
ds = studies["reference"]
fig, ax = plt.subplots(figsize=(5, 3.8), constrained_layout=True)
for var, name in (("vt_rms", "rms v_t"), ("vr_rms", "rms v_r"), ("spin_rms", "rms s")):
    ax.plot(ds["r"], positive(ds[var].values), "o-", ms=3, label=name)
ax.set_yscale("log")
ax.set_xlabel(R_LABEL)
ax.set_ylabel("rms (normalised)")
ax.legend(fontsize=8)
save(fig, out)
