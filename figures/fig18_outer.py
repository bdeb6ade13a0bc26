"""Fig. 18: v_t(r) with the outer ring rotating and the inner ring at rest (normalised by the outer wall speed)."""
from _common import parse, profile_figure

studies, options, out = parse(__doc__)
profile_figure(studies["outer"], "vt_mean", out, note="v_t / (omega_out R_out)")
