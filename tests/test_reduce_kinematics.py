"""Profiles on synthetic runs with known answers: rigid rotation gives v_t = r' Omega / V."""
import numpy as np
import pytest
from synthetic import base_config, write_run

from shearcell_analysis.kinematics import ReductionError, select
from shearcell_analysis.reduce import reduce_run

R_IN, R_OUT, OMEGA_IN = 0.1032, 0.2524, 0.1


def rigid_run(path, omega_cell, times, omega_wall=OMEGA_IN):
    cfg = base_config(R_IN, R_OUT, omega_in=omega_wall)
    # random centres (overlaps do not matter here) so that every profile window has samples
    rng = np.random.default_rng(4)
    n = 3000
    rp = rng.uniform(R_IN + 0.004, R_OUT - 0.004, n)
    th0 = rng.uniform(0, 2 * np.pi, n)
    species = (rng.uniform(size=n) < 0.14).astype(int)
    radius = np.where(species == 1, 8.99e-3, 7.42e-3) / 2
    th = th0[None, :] + omega_cell * np.asarray(times)[:, None]
    pos = np.stack([rp * np.cos(th), rp * np.sin(th)], -1)
    vel = omega_cell * np.stack([-pos[..., 1], pos[..., 0]], -1)
    om = np.full(th.shape, omega_cell)
    write_run(path, times, pos, vel, om, radius, species, cfg)
    return path


def settings(**kw):
    s = {"kinematics": {"start": 0.0, "end": None, "spacing": 0.5},
         "steady": {"start": 0.0, "end": None, "spacing": 0.5}, "steady_blocks": 2, "error_blocks": 2,
         "far_field": {"start": 0.0, "end": None, "spacing": 0.5}}
    s.update(kw)
    return s


def test_rigid_rotation_profile(tmp_path):
    omega_cell = 0.03
    times = np.arange(0, 10, 0.5)
    ds = reduce_run(rigid_run(tmp_path / "rigid.h5", omega_cell, times), settings())
    d = ds.attrs["d_small"]
    good = ds["samples"].values > 0
    assert good.sum() >= 48
    # v_t = Omega r' / (omega_in R_in), sample-averaged over the 1.5 mm window
    r_prime = R_IN + ds["r"].values * d
    expected = omega_cell * r_prime / (OMEGA_IN * R_IN)
    assert np.allclose(ds["vt_mean"].values[good], expected[good], atol=omega_cell * 0.75e-3 / (OMEGA_IN * R_IN))
    assert np.allclose(ds["vr_mean"].values[good], 0, atol=1e-12)
    # a disk turning with the cell spins at Omega: s = -Omega d / (2 omega_in R_in), no scatter
    assert np.allclose(ds["spin_mean"].values[good], -omega_cell * d / (2 * OMEGA_IN * R_IN))
    assert np.allclose(ds["spin_rms"].values[good], 0, atol=1e-12)
    # steady by construction: every block equals the mean
    assert np.allclose(ds["vt_block"].values[:, good], ds["vt_mean"].values[good])
    # no scatter in time: zero block errors; the far-field window here is the kinematics window
    for name in ("vt", "vr", "spin"):
        assert np.allclose(ds[f"{name}_mean_err"].values[good], 0, atol=1e-12)
    assert np.allclose(ds["vt_mean_far"].values[good], ds["vt_mean"].values[good])


def test_far_field_window_and_block_errors_of_a_noisy_run(tmp_path):
    """v_t steps from 0.1 to 0.3 of the wall speed halfway through the run: the kinematics window
    (first half) sees 0.1, the far-field window (all of it) their mean 0.2; the block errors of
    the whole run see the step."""
    times = np.arange(0, 10, 0.5)
    cfg = base_config(R_IN, R_OUT, omega_in=OMEGA_IN)
    rng = np.random.default_rng(5)
    n = 3000
    rp = rng.uniform(R_IN + 0.004, R_OUT - 0.004, n)
    th = np.broadcast_to(rng.uniform(0, 2 * np.pi, n), (times.size, n))
    pos = np.stack([rp * np.cos(th), rp * np.sin(th)], -1)
    et = np.stack([-np.sin(th), np.cos(th)], -1)
    speed = np.where(times[:, None] < 5, 0.1, 0.3) * OMEGA_IN * R_IN     # positions frozen: only v counts
    vel = et * speed[..., None]
    species = np.zeros(n, int)
    path = tmp_path / "step.h5"
    write_run(path, times, pos, vel, np.zeros(th.shape), np.full(n, 7.42e-3 / 2), species, cfg)
    s = settings(kinematics={"start": 0.0, "end": 5.0, "spacing": 0.5})
    ds = reduce_run(path, s)
    good = ds["samples"].values > 0
    assert np.allclose(ds["vt_mean"].values[good], 0.1)
    assert np.allclose(ds["vt_mean_far"].values[good], 0.2)
    assert ds["vt_mean_far"].attrs["snapshots"] == times.size
    # two blocks of the far window: 0.1 and 0.3, standard error of their mean 0.1
    assert np.allclose(ds["vt_mean_far_err"].values[good], 0.1)


def test_wall_speed_normalises(tmp_path):
    """A cell turning with the inner wheel has v_t = 1 at r' = R_in; reversing both keeps it."""
    times = np.arange(0, 5, 0.5)
    for sign in (1, -1):
        ds = reduce_run(rigid_run(tmp_path / f"w{sign}.h5", sign * OMEGA_IN, times, sign * OMEGA_IN), settings())
        good = ds["samples"].values > 0
        r_prime = R_IN + ds["r"].values * ds.attrs["d_small"]
        assert np.allclose(ds["vt_mean"].values[good], (r_prime / R_IN)[good], rtol=1e-2)


def test_every_variable_has_units_and_long_name(tmp_path):
    ds = reduce_run(rigid_run(tmp_path / "r.h5", 0.01, np.arange(0, 3, 0.5)), settings())
    for name, v in {**ds.data_vars, **ds.coords}.items():
        assert "units" in v.attrs and "long_name" in v.attrs, name
    assert "cell_methods" in ds["vt_mean"].attrs
    assert ds.attrs["source"] and ds.attrs["spin_sign_convention"]


def test_window_selection_thins_to_spacing():
    t = 62.8 + 0.1 * np.arange(3000) + 1.3e-5            # on the dt grid, slightly off schedule
    idx = select(t, {"start": 62.8, "end": 122.8, "spacing": 0.2}, "kinematics")
    assert idx.size == 300 and np.all(np.diff(idx) == 2)
    assert select(t, {"start": 62.8, "end": None, "spacing": 0.2}, "fabric").size == 1500
    assert select(t, {"start": 62.8, "end": 122.8, "spacing": 0.1}, "forces").size == 600
    with pytest.raises(ReductionError, match="reduce.kinematics"):
        select(t, {"start": 1000.0, "end": None, "spacing": 0.2}, "kinematics")
