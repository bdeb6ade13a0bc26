"""Fig. 13: distributions p(v_t), p(v_r), p(s) at r = 1, 4, 10 (rings of width 1/2), reference run, linear scale."""
from _common import parse
from _pdfs import pdf_figure

studies, options, out = parse(__doc__)
pdf_figure(studies["reference"], out, semilog=False)
