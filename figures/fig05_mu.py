"""Fig. 5: v_t(r) on a semilog scale for the Coulomb coefficients the paper draws, mu = 1, 0.2 and 0.05 (base case, mu_bottom = 0)."""
from _common import paper_figure, parse, profile_figure

studies, options, out = parse(__doc__)
drawn = paper_figure("5")
profile_figure(studies["mu"], "vt_mean", out, semilog=drawn["scale"] == "semilog", values=drawn["curves"])
