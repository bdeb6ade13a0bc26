"""The seed-combining estimators of shearcell_analysis/ensemble.py against known answers."""
import numpy as np
import pytest

from shearcell_analysis.ensemble import jackknife_variance, rebin_density, seed_mean, seed_stats


def test_mean_and_seed_spread_by_hand():
    x = np.array([[1.0, 10.0], [2.0, 10.0], [4.0, np.nan]])      # 3 seeds, 2 points; one NaN
    mean, se, s, n = seed_stats(x)
    assert mean == pytest.approx([7 / 3, 10.0])
    assert n.tolist() == [3, 2]
    assert s[0] == pytest.approx(np.std([1, 2, 4], ddof=1))
    assert se[0] == pytest.approx(np.std([1, 2, 4], ddof=1) / np.sqrt(3))
    assert s[1] == 0.0 and se[1] == 0.0        # no block errors given: the seeds alone


def test_block_errors_are_the_floor_and_one_seed_uses_them():
    x = np.array([[1.00], [1.01]])                 # seeds agree to 0.01 by chance
    b = np.array([[0.1], [0.1]])                   # each run's own time noise is 0.1
    _, se, _, _ = seed_stats(x, b)
    assert se[0] == pytest.approx(0.1 / np.sqrt(2))
    x = np.array([[1.0], [3.0]])                   # seeds disagree far beyond their block errors
    _, se, s, _ = seed_stats(x, b)
    assert se[0] == pytest.approx(s[0] / np.sqrt(2)) and s[0] == pytest.approx(np.sqrt(2))
    _, se, s, n = seed_stats(np.array([[5.0]]), np.array([[0.3]]))
    assert se[0] == pytest.approx(0.3) and np.isnan(s[0]) and n[0] == 1
    _, se, _, _ = seed_stats(np.array([[5.0]]))
    assert np.isnan(se[0])                         # one seed, no block error: unknown


@pytest.mark.parametrize("tau, sigma_w", [(0.0, 1.0), (1.0, 1.0), (3.0, 0.3)])
def test_standard_error_matches_the_spread_of_ensemble_means(tau, sigma_w):
    """Random-effects model x_s = mu + a_s + e_s, a ~ N(0, tau²) (the initial state), e ~ N(0,
    sigma_w²) (time noise, with its block estimate b_s from 10 blocks). The true standard error of
    the mean over N seeds is sqrt((tau² + sigma_w²) / N): the estimator must not fall below it on
    average, nor exceed it by more than the floor allows, and ±2 SE must cover mu about as often
    as a t interval does."""
    rng = np.random.default_rng(7)
    n_seeds, trials, blocks = 6, 4000, 10
    true_se = np.sqrt((tau ** 2 + sigma_w ** 2) / n_seeds)
    a = rng.normal(0, tau, (trials, n_seeds))
    block_vals = rng.normal(0, sigma_w * np.sqrt(blocks), (trials, n_seeds, blocks))
    x = a + block_vals.mean(axis=2)
    b = block_vals.std(axis=2, ddof=1) / np.sqrt(blocks)
    mean, se, _, _ = seed_stats(x.T, b.T)
    assert np.std(mean) == pytest.approx(true_se, rel=0.05)
    rms_se = np.sqrt(np.mean(se ** 2))
    assert true_se * 0.97 < rms_se < true_se * 1.3
    cover = np.mean(np.abs(mean) < 2 * se)
    assert 0.88 < cover < 0.99, cover


def test_jackknife_of_a_mean_is_the_seed_variance_over_n():
    rng = np.random.default_rng(1)
    x = rng.normal(size=(5, 3))
    drop = np.array([np.delete(x, j, axis=0).mean(axis=0) for j in range(5)])
    assert jackknife_variance(x.mean(0), drop) == pytest.approx(x.var(axis=0, ddof=1) / 5)
    assert np.all(np.isnan(jackknife_variance(1.0, np.array([[1.0]]))))


def test_jackknife_of_a_ratio_matches_the_delta_method():
    """theta = mean(a) / mean(b) over many seeds: jackknife variance ≈ the delta-method one."""
    rng = np.random.default_rng(2)
    n = 400
    a, b = rng.normal(2.0, 0.2, n), rng.normal(4.0, 0.4, n)
    drop = np.array([(a.sum() - a[j]) / (n - 1) / ((b.sum() - b[j]) / (n - 1)) for j in range(n)])
    q = a.mean() / b.mean()
    delta = q ** 2 * (a.var(ddof=1) / n / a.mean() ** 2 + b.var(ddof=1) / n / b.mean() ** 2)
    assert jackknife_variance(q, drop) == pytest.approx(delta, rel=0.05)


def test_rebin_density_keeps_mass_and_shape():
    edges = np.linspace(-1, 1, 21)
    dens = np.full(20, 0.5)                        # uniform on [-1, 1]
    new = np.linspace(-2, 2, 41)
    out = rebin_density(edges, dens, new)
    assert np.sum(out * np.diff(new)) == pytest.approx(1.0)
    assert out[(new[:-1] >= -1) & (new[1:] <= 1)] == pytest.approx(0.5)
    assert out[new[1:] <= -1] == pytest.approx(0.0)
    assert rebin_density(edges, dens, edges) == pytest.approx(dens)
    assert np.all(np.isnan(rebin_density(edges, np.full(20, np.nan), new)))


def test_seed_mean_all_nan_is_nan():
    assert np.isnan(seed_mean(np.array([[np.nan], [np.nan]]))[0])


# ---- combine_point: a study point from its seeds' reduced runs --------------------------------

import xarray as xr  # noqa: E402

from shearcell_analysis.ensemble import combine_point  # noqa: E402


def _run(level, block_err, seed, pdf_lo=-1.0, pdf_hi=1.0, tail=-0.8):
    r = np.linspace(0, 4, 5)
    ds = xr.Dataset(coords={"r": ("r", r), "r_pdf": ("r_pdf", [1.0])})
    ds["vt_mean"] = ("r", np.full(5, level), {"units": "1", "long_name": "v_t", "cell_methods": "time: mean"})
    ds["vt_mean_err"] = ("r", np.full(5, block_err), {"units": "1", "long_name": "block error"})
    ds["vt_rms"] = ("r", np.full(5, 2 * level), {"units": "1", "long_name": "rms"})
    ds["samples"] = ("r", np.full(5, 10))
    edges = np.linspace(pdf_lo, pdf_hi, 5)
    ds.coords["bin_vt"] = ("bin_vt", 0.5 * (edges[1:] + edges[:-1]))
    ds["bin_vt_bounds"] = (("bin_vt", "nv"), np.stack([edges[:-1], edges[1:]], 1))
    ds["pdf_vt"] = (("r_pdf", "bin_vt"), np.full((1, 4), 1.0 / (pdf_hi - pdf_lo)), {"units": "1"})
    ds["force_pdf"] = ("f_bin", np.ones(3), {"tail_exponent": tail, "tail_exponent_err": 0.01, "samples": 7})
    ds.coords["f_bin"] = ("f_bin", [1.0, 2.0, 3.0])
    ds["snap_x"] = ("disk", np.full(3, seed, float))        # one run's snapshot
    ds.attrs["config"] = f'{{"seed": {seed}}}'
    return ds


def test_combine_point_means_errors_and_seed_copies():
    runs = [_run(0.1, 0.001, 1), _run(0.2, 0.001, 2), _run(0.3, 0.001, 3, pdf_lo=-2, pdf_hi=2, tail=-1.0)]
    ds = combine_point(runs)
    assert int(ds["seed_count"]) == 3 and ds["kernel_seed"].values.tolist() == [1, 2, 3]
    assert ds["vt_mean"].values == pytest.approx(0.2)
    assert ds["vt_mean_err"].values == pytest.approx(0.1 / np.sqrt(3))      # S = 0.1 beats the blocks
    assert ds["vt_mean"].attrs["seed_aggregate"] == "mean over seeds"
    assert ds["vt_mean_by_seed"].dims == ("seed", "r")
    assert ds["vt_mean_err_by_seed"].values[:, 0] == pytest.approx([0.001] * 3)
    assert ds["vt_rms"].values == pytest.approx(0.4) and ds["vt_rms_err"].values == pytest.approx(0.2 / np.sqrt(3))
    assert ds["samples"].values.tolist() == [30] * 5
    # the pdf grid spans all seeds' ranges, mass is kept
    e = ds["bin_vt_bounds"].values
    assert e[0, 0] == -2 and e[-1, 1] == 2
    widths = e[:, 1] - e[:, 0]
    assert np.sum(ds["pdf_vt"].values[0] * widths) == pytest.approx(1.0)
    assert ds["force_tail_exponent"].values == pytest.approx(-0.8667, abs=1e-4)
    assert ds["force_pdf"].attrs["tail_exponent"] == pytest.approx(-0.8667, abs=1e-4)
    assert ds["snap_x"].values.tolist() == [1.0] * 3 and "seed_aggregate" not in ds["snap_x"].attrs


def test_combine_point_of_one_seed_keeps_the_block_error():
    ds = combine_point([_run(0.1, 0.004, 5)])
    assert int(ds["seed_count"]) == 1
    assert ds["vt_mean"].values == pytest.approx(0.1) and ds["vt_mean_err"].values == pytest.approx(0.004)
    assert np.all(np.isnan(ds["vt_rms_err"].values))
