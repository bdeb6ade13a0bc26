"""paper_checks.revolutions: the drift of a band's v_t over the first and second half of
a long run's blocks, on a relaxation with a known end."""
import numpy as np
import pytest
import xarray as xr

from paper_checks import revolutions


def study(values_by_seed):
    v = np.asarray(values_by_seed, float)            # (seed, block)
    r = np.linspace(0.0, 20.0, 41)
    data = np.repeat(v[:, :, None], r.size, axis=2)
    ds = xr.Dataset(coords={"r": ("r", r), "block": ("block", np.arange(v.shape[1]))})
    ds["vt_block_by_seed"] = (("seed", "block", "r"), data)
    return ds


def test_drift_is_the_relative_change_along_the_line():
    assert revolutions.drift(np.array([1.0, 0.9, 0.8, 0.7])) == pytest.approx(-0.3 / 0.85)
    assert revolutions.drift(np.full(5, 0.2)) == pytest.approx(0.0)


def test_a_relaxation_that_ends_drifts_in_the_first_half_only():
    b = np.arange(11)
    seeds = [0.11 + 0.07 * np.exp(-b / 1.5) * f for f in (0.9, 1.0, 1.1)]
    text = revolutions.report(study(seeds), [(0.0, 4.0)])
    first = float(text.split("first half (6 blocks): ")[1].split()[0])
    second = float(text.split("second half (5 blocks): ")[1].split()[0])
    assert first < -0.3 and abs(second) < 0.05
    m, se = revolutions.drift_over_seeds(np.asarray(seeds)[:, 6:])
    assert se is not None and se > 0 and m == pytest.approx(second, abs=1e-3)


def test_observables_are_averaged_per_whole_revolution():
    period = 10.0
    t = np.arange(-2.0, 30.0 - 0.05, 0.1)
    run = xr.Dataset({"obs_time": ("obs", t),
                      "obs_torque_inner_ring": ("obs", np.floor(t / period)),
                      "obs_n_contacts": ("obs", np.full(t.size, 7.0))})
    out = revolutions.per_revolution(run, period)
    assert out["obs_torque_inner_ring"] == pytest.approx([0.0, 1.0, 2.0])   # three whole revolutions
    assert out["obs_n_contacts"] == pytest.approx([7.0] * 3)
