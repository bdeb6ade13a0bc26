"""Fig. 7: v_t(r) on a semilog scale with Eq. 5 tangential springs k_t = alpha k_n (alpha = 0: Eq. 4); the paper's alpha values are lost in the OCR."""
from _common import paper_figure, parse, profile_figure

studies, options, out = parse(__doc__)
profile_figure(studies["alpha"], "vt_mean", out, semilog=paper_figure("7")["scale"] == "semilog",
               note="alpha values: our choice")
