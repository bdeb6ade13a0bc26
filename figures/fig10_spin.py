"""Fig. 10: normalised spin s(r) of the reference run (s = 1: rolling without sliding on the inner wheel)."""
from _common import parse, profile_figure

studies, options, out = parse(__doc__)
profile_figure(studies["reference"], "spin_mean", out, note=studies["reference"].attrs.get("spin_sign_convention", "")[:60])
