"""p(f/<f>) normalisation and the tail exponent on exponential samples."""
import numpy as np

from shearcell_analysis.forces import force_pdf, tail_exponent


def test_exponential_samples_give_their_exponent():
    rng = np.random.default_rng(2)
    f = rng.exponential(0.02, 200000)            # x = f/<f> ~ Exp(1): exponent -1
    edges, dens, mean, counts = force_pdf(f, 1e-3, 30, 40)
    b, err, n = tail_exponent(f / mean, 1.0)
    assert abs(b - 1) < 3 * err and err < 0.01
    # normalised over all samples: the histogram integrates to the fraction inside the range
    inside = np.mean((f / mean >= 1e-3) & (f / mean <= 30))
    assert np.isclose((dens * np.diff(edges)).sum(), inside)
    # on log bins the density still follows exp(-x) where bins are well filled
    x = np.sqrt(edges[1:] * edges[:-1])
    ok = (counts > 1000) & (x > 0.05)
    assert np.allclose(dens[ok], np.exp(-x[ok]), rtol=0.1)


def test_other_exponent():
    rng = np.random.default_rng(5)
    x = rng.exponential(1 / 0.6, 100000)         # exp(-0.6 x) in the tail
    b, err, _ = tail_exponent(x, 2.0)
    assert abs(b - 0.6) < 3 * err
