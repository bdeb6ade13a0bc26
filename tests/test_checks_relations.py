"""Each relation type of paper_checks on small inputs whose verdict is known: a case on each side
of its bound and one whose interval straddles it (INCONCLUSIVE), and the seeds that would decide
a straddling case."""
import math

import numpy as np
import pytest

from paper_checks.intervals import all_of, any_of, seeds_to_decide, sign_state
from paper_checks.values import FAIL, INCONCLUSIVE, PASS, NotComputable, Profile, ProfilePair, Scalar, Series
from paper_checks.relations import RELATIONS, local_maxima

P, F, U = PASS, FAIL, INCONCLUSIVE


def verdict(kind, measured, **params):
    return RELATIONS[kind](measured, **params).verdict


# ---- the interval logic itself --------------------------------------------------------------

@pytest.mark.parametrize("m, sigma, strict, expected", [
    (0.5, 0.2, False, P),     # 0.5 - 0.4 > 0
    (-0.5, 0.2, False, F),    # -0.5 + 0.4 < 0
    (0.3, 0.2, False, U),     # [-0.1, 0.7] holds 0
    (-0.3, 0.2, False, U),
    (0.0, 0.0, False, P),     # a point on a non-strict bound holds
    (0.0, 0.0, True, F),      # ... and fails a strict one
    (0.4, 0.2, False, P),     # lower end exactly on the bound (non-strict)
    (0.4, 0.2, True, U),      # ... is not enough for a strict one
])
def test_sign_state(m, sigma, strict, expected):
    assert sign_state(m, sigma, 2.0, strict) == expected


def test_three_valued_and_or():
    assert all_of([P, P]) == P and all_of([P, U]) == U and all_of([U, F]) == F and all_of([]) == P
    assert any_of([F, F]) == F and any_of([F, U]) == U and any_of([U, P]) == P and any_of([]) == F


def test_seeds_to_decide_is_the_1_over_sqrt_n_projection():
    # margin 0.05, sigma 0.04 from 4 seeds, k = 2: decided once 2 * 0.04 * sqrt(4 / n) < 0.05,
    # i.e. n > 4 * (0.08 / 0.05)^2 = 10.24
    def at(scale):
        return sign_state(0.05, 0.04 * scale, 2.0)
    assert at(1.0) == U
    assert seeds_to_decide(at, 4) == (11, P)
    assert at(math.sqrt(4 / 10)) == U and at(math.sqrt(4 / 11)) == P
    # the other side of the bound is decided as FAIL with the same count
    assert seeds_to_decide(lambda s: sign_state(-0.05, 0.04 * s, 2.0), 4) == (11, F)
    # a central value on the bound is decided by no seed count
    assert seeds_to_decide(lambda s: sign_state(0.0, 0.04 * s, 2.0, strict=True), 4) == (None, None)


# ---- scalar relations -------------------------------------------------------------------------

@pytest.mark.parametrize("value, err, expected", [
    (2.45e-3, 0.0, P),         # 2% off, inside 5%
    (2.18e-3, 0.0, F),         # the density-mass reading, 9% off
    (2.18e-3, 3e-5, F),        # 2 sigma do not reach the tolerance
    (2.18e-3, 2e-4, U),        # a large error straddles it (no longer a pass)
    (2.45e-3, 2e-5, P),        # the whole interval inside
    (2.45e-3, 5e-5, U),        # the interval sticks out of the upper edge 2.52e-3
])
def test_close_relative(value, err, expected):
    assert verdict("close", Scalar(value, err), value=2.4e-3, rel_tol=0.05) == expected


def test_close_absolute_and_n_sigma():
    assert verdict("close", Scalar(0.28), value=0.3, abs_tol=0.05) == P
    assert verdict("close", Scalar(0.22), value=0.3, abs_tol=0.05) == F
    assert verdict("close", Scalar(0.26, 0.01), value=0.3, abs_tol=0.05) == U     # [0.24, 0.28]
    assert verdict("close", Scalar(0.26, 0.01), value=0.3, abs_tol=0.05, n_sigma=1) == P
    assert verdict("close", Scalar(0.24, 0.01), value=0.3, abs_tol=0.05, n_sigma=0) == F


def test_close_needs_one_tolerance():
    with pytest.raises(ValueError):
        verdict("close", Scalar(1.0), value=1.0)


@pytest.mark.parametrize("x, err, expected", [
    (0.8, 0.01, P),
    (1.3, 0.01, F),
    (0.4, 0.05, F),     # [0.3, 0.5] below 0.6
    (0.55, 0.03, U),    # [0.49, 0.61] straddles 0.6
    (1.0, 0.03, U),     # [0.94, 1.06] straddles 1.05
    (0.8, 0.3, U),      # wider than the whole range
])
def test_within(x, err, expected):
    assert verdict("within", Scalar(x, err), lo=0.6, hi=1.05) == expected


def test_at_most_and_at_least():
    assert verdict("at_most", Scalar(0.05), bound=0.1) == P
    assert verdict("at_most", Scalar(0.3, 0.01), bound=0.1) == F
    assert verdict("at_most", Scalar(0.09, 0.01), bound=0.1) == U
    assert verdict("at_most", Scalar(0.11, 0.01), bound=0.1) == U
    assert verdict("at_most", Scalar(1.0), bound=1.0, strict=True) == F
    assert verdict("at_least", Scalar(2.5), bound=2.0) == P
    assert verdict("at_least", Scalar(1.5, 0.1), bound=2.0) == F
    assert verdict("at_least", Scalar(1.9, 0.1), bound=2.0) == U
    assert verdict("at_least", Scalar(2.1, 0.1), bound=2.0) == U
    assert verdict("at_least", Scalar(0.0), bound=0.0, strict=True) == F


def test_not_finite_is_not_computable():
    with pytest.raises(NotComputable):
        verdict("at_most", Scalar(float("nan")), bound=1.0)


# ---- ordered ----------------------------------------------------------------------------------

def test_ordered():
    s = Series([0.1, 0.2, 0.3], [0.01, 0.01, 0.01], ["a", "b", "c"])
    assert verdict("ordered", s, order="increasing") == P
    assert verdict("ordered", s, order="decreasing") == F
    close = Series([0.10, 0.105, 0.11], [0.01, 0.01, 0.01], ["a", "b", "c"])
    assert verdict("ordered", close, order="increasing") == U        # steps inside their errors
    assert verdict("ordered", close, order="increasing", n_sigma=0) == P
    one_wrong = Series([0.10, 0.105, 0.05], [0.01, 0.01, 0.001], ["a", "b", "c"])
    assert verdict("ordered", one_wrong, order="increasing") == F    # a sure step against the order
    with pytest.raises(NotComputable):
        verdict("ordered", Series([0.1], [0.0], ["a"]), order="increasing")


# ---- sign changes -----------------------------------------------------------------------------

def test_sign_changes_counts_only_significant_points():
    x = np.linspace(0.2, 4.2, 21)
    osc = 0.3 * np.exp(-x / 1.5) * np.cos(np.pi * x)
    assert verdict("sign_changes", Profile(x, osc), min_count=2, x_range=[0, 4.5], min_abs=0.01) == P
    noise = 0.005 * np.cos(7 * x)              # wiggles below min_abs
    assert verdict("sign_changes", Profile(x, noise), min_count=2, x_range=[0, 4.5], min_abs=0.01) == F
    one = np.where(x < 2, 0.2, -0.2)
    assert verdict("sign_changes", Profile(x, one), min_count=2, x_range=[0, 4.5]) == F
    small_err = np.full_like(x, 0.005)
    assert verdict("sign_changes", Profile(x, osc, small_err), min_count=2, x_range=[0, 4.5], min_abs=0.01) == P
    big_err = np.full_like(x, 1.0)             # every point inside its error bar: could be anything
    assert verdict("sign_changes", Profile(x, osc, big_err), min_count=2, x_range=[0, 4.5]) == U
    # a sure single change, and an error large enough to allow a second one but not certify it
    step = np.where(x < 2, 0.2, -0.2)
    step[-1] = 0.01
    err = np.full_like(x, 0.001)
    err[-1] = 0.05
    j = RELATIONS["sign_changes"](Profile(x, step, err), min_count=2, x_range=[0, 4.5])
    assert j.verdict == U and "1–2" in j.ours


def test_sign_changes_fewest_and_most_by_brute_force():
    from itertools import product
    from paper_checks.relations import _changes, _fewest_most_changes
    rng = np.random.default_rng(3)
    for _ in range(200):
        opts = [set(rng.choice([-1, 0, 1], size=rng.integers(1, 4), replace=False).tolist())
                for _ in range(rng.integers(1, 7))]
        counts = [_changes(seq) for seq in product(*[sorted(o) for o in opts])]
        fewest, most = _fewest_most_changes(opts)
        assert (fewest, most) == (min(counts), max(counts)), opts


# ---- crossing ---------------------------------------------------------------------------------

def test_crossing_position():
    x = np.linspace(0.2, 14, 40)
    a, b = 0.7 * np.exp(-x / 1.0), 0.5 * np.exp(-x / 1.06)
    assert verdict("crossing", ProfilePair(x, a, b), value=6.0, tol=2.0) == P
    assert verdict("crossing", ProfilePair(x, a, b), value=2.0, tol=1.0) == F
    assert verdict("crossing", ProfilePair(x, a, 0.5 * a), value=6.0, tol=2.0) == F  # never cross


def test_crossing_with_errors_each_side_and_straddling():
    x = np.linspace(0.0, 12.0, 49)                 # spacing 0.25
    d = np.tanh((6.0 - x) / 1.5) * 0.1             # crosses at 6
    zero = np.zeros_like(x)
    small = np.full_like(x, 0.002)                 # only the points next to 6 are unsure
    assert verdict("crossing", ProfilePair(x, d, zero, small, small), value=6.0, tol=2.0) == P
    assert verdict("crossing", ProfilePair(x, d, zero, small, small), value=11.0, tol=2.0) == F
    # errors (0.085 at 2 SE) that leave the first crossing anywhere between 4.1 and 7.9: inside
    # 6 ± 2, but not inside 6 ± 1
    big = np.full_like(x, 0.03)
    assert verdict("crossing", ProfilePair(x, d, zero, big, big), value=6.0, tol=2.0) == P
    j = RELATIONS["crossing"](ProfilePair(x, d, zero, big, big), value=6.0, tol=1.0)
    assert j.verdict == U and "first crossing in" in j.ours
    # errors above the whole signal: the curves may not cross at all
    huge = np.full_like(x, 0.1)
    assert verdict("crossing", ProfilePair(x, d, zero, huge, huge), value=6.0, tol=2.0) == U


def test_crossing_ignores_noise_crossings():
    x = np.linspace(0.2, 14, 40)
    a = np.where(x < 6, 0.5, 1e-4) + 1e-5 * np.sin(9 * x)
    b = np.where(x < 6, 0.4, 1e-4) + 1e-5 * np.cos(9 * x)
    err = np.full_like(x, 1e-4)
    # beyond 6 the curves are equal within noise: a crossing may or may not be there
    j = RELATIONS["crossing"](ProfilePair(x, a, b, err, err), value=6.0, tol=2.0)
    assert j.verdict == U
    # with a tenth of that noise the wiggles are sure, and the first of them (just past 6) is in range
    assert verdict("crossing", ProfilePair(x, a, b, err / 100, err / 100), value=6.0, tol=2.0) == P
    # the same curves, asked for a crossing at 12 ± 1, cannot pass: 6 is the only possible place
    assert verdict("crossing", ProfilePair(x, a, b, err, err), value=12.0, tol=1.0) == U
    assert verdict("crossing", ProfilePair(x, a, b, err / 100, err / 100), value=12.0, tol=1.0) == F


# ---- peaks ------------------------------------------------------------------------------------

def _bumps(ang, centres, base=0.2):
    y = np.full_like(ang, base)
    for c in centres:
        d = ((ang - c) + 90) % 180 - 90
        y += np.exp(-0.5 * (d / 7) ** 2)
    return y


def test_peaks_at_circular():
    ang = np.arange(-85.0, 90.1, 5.0)
    tri = Profile(ang, _bumps(ang, [90, -30, 30]))
    assert verdict("peaks_at", tri, positions=[90, -30, 30], tol=10, period=180) == P
    two = Profile(ang, _bumps(ang, [-30, 30]))
    assert verdict("peaks_at", two, positions=[90, -30, 30], tol=10, period=180) == F
    shifted = Profile(ang, _bumps(ang, [90, -50, 50]))
    assert verdict("peaks_at", shifted, positions=[90, -30, 30], tol=10, period=180) == F
    with pytest.raises(NotComputable):
        verdict("peaks_at", Profile(ang, np.ones_like(ang)), positions=[0], tol=10)


def test_peaks_at_with_bin_errors():
    ang = np.arange(-85.0, 90.1, 5.0)
    y = _bumps(ang, [90, -30, 30])
    small = np.full_like(ang, 0.01)
    assert verdict("peaks_at", Profile(ang, y, small), positions=[90, -30, 30], tol=10, period=180) == P
    # errors as large as the peaks: each peak could be a wiggle
    big = np.full_like(ang, 0.5)
    assert verdict("peaks_at", Profile(ang, y, big), positions=[90, -30, 30], tol=10, period=180) == U
    # a weak fourth maximum at 60: clearly below the cut with small errors, unsure with large ones
    y4 = y + 0.07 * np.exp(-0.5 * ((ang - 60) / 4) ** 2)
    assert verdict("peaks_at", Profile(ang, y4, small / 10), positions=[90, -30, 30], tol=10, period=180) == P
    mid = np.full_like(ang, 0.04)
    assert verdict("peaks_at", Profile(ang, y4, mid), positions=[90, -30, 30], tol=10, period=180) == U
    # the same maximum made tall: a sure extra peak
    y5 = y + 0.6 * np.exp(-0.5 * ((ang - 60) / 4) ** 2)
    assert verdict("peaks_at", Profile(ang, y5, small), positions=[90, -30, 30], tol=10, period=180) == F


def test_local_maxima_prominence_and_base():
    y = np.array([0.0, 1.0, 0.2, 0.5, 0.1, 2.0, 0.0])
    got = {i: (p, b) for i, p, b in local_maxima(y)}
    assert got[1] == (pytest.approx(0.9), 4)       # separated from 2.0 by the minimum 0.1 at 4
    assert got[3] == (pytest.approx(0.3), 2)       # from 1.0 by 0.2 at 2, the higher of its bases
    assert got[5][0] == pytest.approx(2.0)


def test_peaks_at_linear_axis():
    v = np.linspace(-1, 1, 201)
    bimodal = np.exp(-0.5 * (v / 0.05) ** 2) + np.exp(-0.5 * ((v - 0.6) / 0.1) ** 2)
    assert verdict("peaks_at", Profile(v, bimodal), positions=[0.0, 0.6], tol=0.1) == P
    single = np.exp(-0.5 * ((v - 0.2) / 0.15) ** 2)
    assert verdict("peaks_at", Profile(v, single), positions=[0.0, 0.6], tol=0.1) == F
    spiky = bimodal + 0.8 * (np.arange(v.size) % 17 == 0)   # many tall noise spikes
    assert verdict("peaks_at", Profile(v, spiky), positions=[0.0, 0.6], tol=0.1) == F
    small_noise = bimodal + 0.02 * np.sin(40 * v)          # wiggles below the prominence cut
    assert verdict("peaks_at", Profile(v, small_noise), positions=[0.0, 0.6], tol=0.1) == P
