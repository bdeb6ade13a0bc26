"""Fig. 16: spin s(r) for three volume fractions phi (config figures.fig16_phi)."""
from _common import parse, profile_figure

studies, options, out = parse(__doc__)
profile_figure(studies["phi"], "spin_mean", out, values=options.get("fig16_phi"))
