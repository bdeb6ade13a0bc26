"""Fig. 4: mean tangential velocity v_t(r) of the base case (Eq. 4, mu_bottom = 0); the experimental curve is not in the paper's text."""
from _common import parse, profile_figure

studies, options, out = parse(__doc__)
profile_figure(studies["base"], "vt_mean", out, note="simulation only: no digitised experiment")
