"""Fig. 11: sketch of two radially adjacent disks rolling over each other: neighbouring layers spin in opposite senses."""
import matplotlib.pyplot as plt
import numpy as np
from _common import config_of, disks, parse, save

studies, options, out = parse(__doc__)
d = config_of(studies["reference"])["species"][0]["diameter"]
a = d / 2
fig, ax = plt.subplots(figsize=(4, 4), constrained_layout=True)
ax.axhline(0, color="k", lw=2)
ax.text(0, -0.15 * d, "inner wheel, moving right", ha="center", va="top", fontsize=8)
centres = [(0, a), (0, 3 * a)]
disks(ax, [c[0] for c in centres], [c[1] for c in centres], [a, a], color="none", edgecolor="k")
for k, (x, y) in enumerate(centres):
    sense = -1 if k == 0 else 1          # clockwise on the wheel, counter-clockwise above
    t = np.linspace(0.3, 2.2, 30) * sense
    ax.plot(x + 0.6 * a * np.cos(t), y + 0.6 * a * np.sin(t), color="C3")
    ax.annotate("", xy=(x + 0.6 * a * np.cos(t[-1]), y + 0.6 * a * np.sin(t[-1])),
                xytext=(x + 0.6 * a * np.cos(t[-2]), y + 0.6 * a * np.sin(t[-2])),
                arrowprops=dict(arrowstyle="->", color="C3"))
    ax.text(x + 1.2 * a, y, "s > 0" if k == 0 else "s < 0", va="center", fontsize=8)
ax.annotate("", xy=(1.5 * a, -0.05 * d), xytext=(-1.5 * a, -0.05 * d), arrowprops=dict(arrowstyle="->"))
ax.set_xlim(-2.5 * a, 2.5 * a)
ax.set_ylim(-a, 5 * a)
ax.set_aspect("equal")
ax.set_axis_off()
save(fig, out)
