"""Fig. 8: v_t(r) on a semilog scale for several bottom-friction coefficients mu_bottom."""
from _common import parse, profile_figure

studies, options, out = parse(__doc__)
profile_figure(studies["mu_bottom"], "vt_mean", out, semilog=True)
