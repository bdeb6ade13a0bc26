"""Fig. 14: the distributions of Fig. 13 on a semilog scale, showing their exponential flanks."""
from _common import parse
from _pdfs import pdf_figure

studies, options, out = parse(__doc__)
pdf_figure(studies["reference"], out, semilog=True)
