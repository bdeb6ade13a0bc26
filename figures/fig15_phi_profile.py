"""Fig. 15: v_t(r) on a semilog scale for several volume fractions phi (paper definition; mu_bottom = 2e-5)."""
from _common import parse, profile_figure

studies, options, out = parse(__doc__)
profile_figure(studies["phi"], "vt_mean", out, semilog=True)
