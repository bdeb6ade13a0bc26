"""Fig. 15: v_t(r) on linear axes for several volume fractions phi (paper definition; mu_bottom = 2e-5)."""
from _common import paper_figure, parse, profile_figure

studies, options, out = parse(__doc__)
drawn = paper_figure("15")
profile_figure(studies["phi"], "vt_mean", out, semilog=drawn["scale"] == "semilog", values=drawn["curves"])
