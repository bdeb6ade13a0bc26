"""Each relation type of paper_checks on small inputs whose verdict is known, both ways."""
import numpy as np
import pytest

from paper_checks.model import NotComputable, Profile, ProfilePair, Scalar, Series
from paper_checks.relations import RELATIONS


def judge(kind, measured, **params):
    return RELATIONS[kind](measured, **params).passed


@pytest.mark.parametrize("value, err, passed", [
    (2.45e-3, 0.0, True),      # 2% off, inside 5%
    (2.18e-3, 0.0, False),     # the density-mass reading, 9% off
    (2.18e-3, 3e-5, False),    # 2 sigma do not rescue it
    (2.18e-3, 2e-4, True),     # a large error does (widening is by design)
])
def test_close_relative(value, err, passed):
    assert judge("close", Scalar(value, err), value=2.4e-3, rel_tol=0.05) is passed


def test_close_absolute_and_n_sigma_zero():
    assert judge("close", Scalar(0.28), value=0.3, abs_tol=0.05)
    assert not judge("close", Scalar(0.22), value=0.3, abs_tol=0.05)
    assert not judge("close", Scalar(0.24, 0.01), value=0.3, abs_tol=0.05, n_sigma=0)


def test_close_needs_one_tolerance():
    with pytest.raises(ValueError):
        judge("close", Scalar(1.0), value=1.0)


def test_within():
    assert judge("within", Scalar(0.8, 0.01), lo=0.6, hi=1.05)
    assert not judge("within", Scalar(1.3, 0.01), lo=0.6, hi=1.05)
    assert not judge("within", Scalar(0.4, 0.05), lo=0.6, hi=1.05)
    assert judge("within", Scalar(0.55, 0.03), lo=0.6, hi=1.05)  # within 2 sigma of the bound


def test_at_most_and_at_least():
    assert judge("at_most", Scalar(0.05), bound=0.1)
    assert not judge("at_most", Scalar(0.3, 0.01), bound=0.1)
    assert not judge("at_most", Scalar(1.0), bound=1.0, strict=True)
    assert judge("at_least", Scalar(2.5), bound=2.0)
    assert not judge("at_least", Scalar(1.5, 0.1), bound=2.0)
    assert not judge("at_least", Scalar(0.0), bound=0.0, strict=True, n_sigma=0)


def test_not_finite_is_not_computable():
    with pytest.raises(NotComputable):
        judge("at_most", Scalar(float("nan")), bound=1.0)


def test_sign_changes_counts_only_significant_points():
    x = np.linspace(0.2, 4.2, 21)
    osc = 0.3 * np.exp(-x / 1.5) * np.cos(np.pi * x)
    assert judge("sign_changes", Profile(x, osc), min_count=2, x_range=[0, 4.5], min_abs=0.01)
    noise = 0.005 * np.cos(7 * x)              # wiggles below min_abs
    assert not judge("sign_changes", Profile(x, noise), min_count=2, x_range=[0, 4.5], min_abs=0.01)
    one = np.where(x < 2, 0.2, -0.2)
    assert not judge("sign_changes", Profile(x, one), min_count=2, x_range=[0, 4.5])
    big_err = np.full_like(x, 1.0)             # every point inside its error bar
    assert not judge("sign_changes", Profile(x, osc, big_err), min_count=2, x_range=[0, 4.5])


def test_crossing_position():
    x = np.linspace(0.2, 14, 40)
    a, b = 0.7 * np.exp(-x / 1.0), 0.5 * np.exp(-x / 1.06)
    assert judge("crossing", ProfilePair(x, a, b), value=6.0, tol=2.0)
    assert not judge("crossing", ProfilePair(x, a, b), value=2.0, tol=1.0)
    assert not judge("crossing", ProfilePair(x, a, 0.5 * a), value=6.0, tol=2.0)  # never cross


def test_crossing_ignores_noise_crossings():
    x = np.linspace(0.2, 14, 40)
    a = np.where(x < 6, 0.5, 1e-4) + 1e-5 * np.sin(9 * x)
    b = np.where(x < 6, 0.4, 1e-4) + 1e-5 * np.cos(9 * x)
    err = np.full_like(x, 1e-4)
    j = RELATIONS["crossing"](ProfilePair(x, a, b, err, err), value=6.0, tol=2.0)
    assert not j.passed and j.ours == "no crossing"


def test_ordered():
    s = Series([0.1, 0.2, 0.3], [0.01, 0.01, 0.01], ["a", "b", "c"])
    assert judge("ordered", s, order="increasing")
    assert not judge("ordered", s, order="decreasing")
    close = Series([0.10, 0.105, 0.11], [0.01, 0.01, 0.01], ["a", "b", "c"])
    assert judge("ordered", close, order="increasing")
    assert not judge("ordered", close, order="increasing", significant=True)
    with pytest.raises(NotComputable):
        judge("ordered", Series([0.1], [0.0], ["a"]), order="increasing")


def test_peaks_at_circular():
    ang = np.arange(-85.0, 90.1, 5.0)

    def bumps(centres):
        y = np.full_like(ang, 0.2)
        for c in centres:
            d = ((ang - c) + 90) % 180 - 90
            y += np.exp(-0.5 * (d / 7) ** 2)
        return y

    tri = Profile(ang, bumps([90, -30, 30]))
    assert judge("peaks_at", tri, positions=[90, -30, 30], tol=10, period=180)
    two = Profile(ang, bumps([-30, 30]))
    assert not judge("peaks_at", two, positions=[90, -30, 30], tol=10, period=180)
    shifted = Profile(ang, bumps([90, -50, 50]))
    assert not judge("peaks_at", shifted, positions=[90, -30, 30], tol=10, period=180)
    with pytest.raises(NotComputable):
        judge("peaks_at", Profile(ang, np.ones_like(ang)), positions=[0], tol=10)


def test_peaks_at_linear_axis():
    v = np.linspace(-1, 1, 201)
    bimodal = np.exp(-0.5 * (v / 0.05) ** 2) + np.exp(-0.5 * ((v - 0.6) / 0.1) ** 2)
    assert judge("peaks_at", Profile(v, bimodal), positions=[0.0, 0.6], tol=0.1)
    single = np.exp(-0.5 * ((v - 0.2) / 0.15) ** 2)
    assert not judge("peaks_at", Profile(v, single), positions=[0.0, 0.6], tol=0.1)
    spiky = bimodal + 0.8 * (np.arange(v.size) % 17 == 0)   # many tall noise spikes
    assert not judge("peaks_at", Profile(v, spiky), positions=[0.0, 0.6], tol=0.1)
    small_noise = bimodal + 0.02 * np.sin(40 * v)          # wiggles below the prominence cut
    assert judge("peaks_at", Profile(v, small_noise), positions=[0.0, 0.6], tol=0.1)
