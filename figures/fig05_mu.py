"""Fig. 5: v_t(r) on a semilog scale for several Coulomb coefficients mu (base case, mu_bottom = 0)."""
from _common import parse, profile_figure

studies, options, out = parse(__doc__)
profile_figure(studies["mu"], "vt_mean", out, semilog=True)
