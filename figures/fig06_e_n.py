"""Fig. 6: v_t(r) for several restitution coefficients e_n (gamma_n derived from e_n; mu = 0.44, mu_bottom = 0)."""
from _common import parse, profile_figure

studies, options, out = parse(__doc__)
profile_figure(studies["e_n"], "vt_mean", out)
