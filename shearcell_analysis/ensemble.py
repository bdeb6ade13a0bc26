"""Combining the seeds of one study point: the estimators of docs/statistics.md.

A study point is an ensemble of N runs that differ only in the kernel `seed` (species order on
the lattice and initial velocities). Each run s gives a time average x_s and, where the
reduction has one, its within-run standard error b_s from blocks of snapshots. The point's value
is the mean over seeds

    x̄ = (1/N) Σ_s x_s,

and its standard error

    SE = sqrt( max(S², mean_s b_s²) / N ),   S² = Σ_s (x_s − x̄)² / (N − 1),

i.e. the seed-to-seed variance (which already holds the time noise of each run, plus the spread
of the initial states), never taken below what the runs' own time blocks say (S² from a few seeds
can fall below it by chance; the block variances have many more degrees of freedom). One seed:
SE = b_1, the time blocks alone; without block errors: S / √N, undefined (NaN) for one seed.
NaN entries (an empty window in one run) are left out element by element.
"""
from __future__ import annotations

import numpy as np


def seed_mean(values):
    """Mean over the first axis (seeds), NaNs left out; NaN where no seed has a value."""
    v = np.asarray(values, float)
    n = np.isfinite(v).sum(axis=0)
    s = np.where(np.isfinite(v), v, 0.0).sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(n > 0, s / np.maximum(n, 1), np.nan)


def seed_stats(values, block_errors=None):
    """(mean, standard error, seed standard deviation S, seeds counted) over axis 0.

    values: [N, ...] per-seed time averages; block_errors: [N, ...] their within-run standard
    errors or None."""
    v = np.asarray(values, float)
    ok = np.isfinite(v)
    n = ok.sum(axis=0)
    mean = seed_mean(v)
    dev2 = np.where(ok, (v - mean) ** 2, 0.0).sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        s2 = np.where(n > 1, dev2 / np.maximum(n - 1, 1), np.nan)
    if block_errors is None:
        var = s2
    else:
        b = np.asarray(block_errors, float)
        bok = ok & np.isfinite(b)
        nb = bok.sum(axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            b2 = np.where(nb > 0, np.where(bok, b ** 2, 0.0).sum(axis=0) / np.maximum(nb, 1), np.nan)
        var = np.where(n > 1, np.fmax(s2, b2), b2)
    with np.errstate(invalid="ignore", divide="ignore"):
        se = np.where(n > 0, np.sqrt(var / np.maximum(n, 1)), np.nan)
    return mean, se, np.sqrt(s2), n


def rebin_density(edges, density, new_edges):
    """A histogram density on `edges` redistributed onto `new_edges`, the density taken as
    uniform inside each old bin (the cumulative distribution interpolated linearly). Mass outside
    the new range is lost; a NaN density (an empty ring) stays NaN."""
    edges = np.asarray(edges, float)
    dens = np.asarray(density, float)
    if not np.all(np.isfinite(dens)):
        return np.full(len(new_edges) - 1, np.nan)
    cdf = np.concatenate([[0.0], np.cumsum(dens * np.diff(edges))])
    c = np.interp(new_edges, edges, cdf, left=0.0, right=cdf[-1])
    return np.diff(c) / np.diff(new_edges)


def jackknife_variance(theta_full, theta_drop):
    """Delete-one jackknife variance of an estimate from the N estimates with one seed left out:
    (N − 1)/N Σ_j (θ_−j − mean_j θ_−j)². For a mean it equals S²/N exactly."""
    t = np.asarray(theta_drop, float)
    n = t.shape[0]
    if n < 2:
        return np.full(np.shape(theta_full), np.nan)
    return (n - 1) / n * ((t - t.mean(axis=0)) ** 2).sum(axis=0)


# ---- one study point from the reduced runs of its seeds (docs/data-format.md §3) --------------

import json  # noqa: E402

import xarray as xr  # noqa: E402

# Grids every run of a study point shares; data-driven pdf bins (bin_vt, bin_vr, bin_spin) are
# redistributed onto one grid first. A variable on other dims (disks, contacts, the snapshot,
# observables) is one run's: the study keeps the first seed's.
POINT_DIMS = {"r", "r_phi", "block", "ring", "angle", "r_pdf", "f_bin", "bin_vt", "bin_vr", "bin_spin"}
# Per-run standard errors from time blocks: the floor of their variable's combined error.
BLOCK_ERRORS = {"vt_mean": "vt_mean_err", "vr_mean": "vr_mean_err", "spin_mean": "spin_mean_err",
                "vt_mean_far": "vt_mean_far_err"}
# Counts add up over seeds instead of averaging.
COUNTS = {"samples", "pdf_count", "fabric_count"}
PDF_BINS = ("bin_vt", "bin_vr", "bin_spin")
AGG_ATTR = "seed_aggregate"


def _common_pdf_bins(runs):
    """Each run's pdf bins span its own pooled range: one grid over all seeds' ranges, the same
    number of bins, every run's densities redistributed onto it (rebin_density)."""
    out = [r.copy() for r in runs]
    for dim in PDF_BINS:
        bounds = f"{dim}_bounds"
        if not all(dim in r.dims and bounds in r for r in runs):
            continue
        lo = min(float(r[bounds].values.min()) for r in runs)
        hi = max(float(r[bounds].values.max()) for r in runs)
        nb = runs[0].sizes[dim]
        edges = np.linspace(lo, hi, nb + 1)
        var = "pdf_" + dim[4:]
        for k, r in enumerate(runs):
            e = np.concatenate([r[bounds].values[:, 0], r[bounds].values[-1:, 1]])
            dens = np.stack([rebin_density(e, row, edges) for row in r[var].values])
            o = out[k].drop_vars([var, bounds, dim])
            o.coords[dim] = xr.Variable(dim, 0.5 * (edges[1:] + edges[:-1]), r[dim].attrs)
            o[bounds] = xr.Variable((dim, "nv"), np.stack([edges[:-1], edges[1:]], 1), r[bounds].attrs)
            o[var] = xr.Variable(r[var].dims, dens, r[var].attrs)
            out[k] = o
    return out


def _point_vars(run):
    """Names of the run's variables that the seeds of a point average."""
    out = []
    for name, da in run.data_vars.items():
        if name.endswith("_bounds") or name in COUNTS or not da.dims:
            continue
        if set(da.dims) <= POINT_DIMS:
            out.append(name)
    return out


def combine_point(runs, kernel_seeds=None, run_ids=None):
    """The Dataset of one study point from the reduced Datasets of its seeds.

    For each variable X on the shared grids: X = mean over seeds, X_err = its standard error
    (seed_stats; the runs' block errors X_err are the floor where they exist), X_by_seed = each
    run's X along dim `seed` (block errors too: vt_mean_err_by_seed). Counts are summed; the
    force-tail exponent becomes the variable force_tail_exponent (seed-combined like the rest);
    per-disk variables and attrs are the first seed's. `seed_count` and `kernel_seed` say which
    seeds stand behind the point."""
    runs = _common_pdf_bins(list(runs))
    n = len(runs)
    first = runs[0]
    names = _point_vars(first)
    errors = set(BLOCK_ERRORS.values())
    ds = first.drop_vars([v for v in first.data_vars if v in names or v in COUNTS])
    ds.coords["seed"] = xr.Variable("seed", np.arange(n), {"units": "1", "long_name": "seed index within the study point"})
    for name in names:
        if name in errors or any(name not in r for r in runs):
            continue
        stack = np.stack([r[name].values for r in runs])
        err_name = BLOCK_ERRORS.get(name)
        block = np.stack([r[err_name].values for r in runs]) if err_name and all(err_name in r for r in runs) else None
        mean, se, _, _ = seed_stats(stack, block)
        attrs = dict(first[name].attrs)
        cm = attrs.get("cell_methods", "")
        dims = first[name].dims
        ds[name] = xr.Variable(dims, mean, {**attrs, AGG_ATTR: "mean over seeds",
                                            "cell_methods": (cm + " seed: mean").strip()})
        how = ("max(seed variance, mean block variance) / seeds" if block is not None
               else "seed variance / seeds (NaN for one seed)")
        ds[f"{name}_err"] = xr.Variable(dims, se, {"units": attrs.get("units", "1"),
                                                   "long_name": f"standard error of {name} over seeds",
                                                   AGG_ATTR: "standard error", "estimator": f"sqrt({how})"})
        ds[f"{name}_by_seed"] = xr.Variable(("seed",) + dims, stack,
                                            {**attrs, "long_name": f"{attrs.get('long_name', name)}, each seed"})
        if block is not None:
            ds[f"{err_name}_by_seed"] = xr.Variable(("seed",) + dims, block,
                                                    {**first[err_name].attrs, "long_name": f"{first[err_name].attrs.get('long_name', err_name)}, each seed (time blocks)"})
    for name in COUNTS:
        if all(name in r for r in runs):
            ds[name] = xr.Variable(first[name].dims, np.sum([r[name].values for r in runs], axis=0),
                                   {**first[name].attrs, "long_name": f"{first[name].attrs.get('long_name', name)}, all seeds"})
    if all("force_pdf" in r for r in runs):
        k = np.array([float(r["force_pdf"].attrs.get("tail_exponent", np.nan)) for r in runs])
        ke = np.array([float(r["force_pdf"].attrs.get("tail_exponent_err", np.nan)) for r in runs])
        mean, se, _, _ = seed_stats(k[:, None], ke[:, None])
        ds["force_tail_exponent"] = xr.Variable((), mean[0], {"units": "1", AGG_ATTR: "mean over seeds",
                                                              "long_name": "tail exponent of p(f/<f>) (maximum likelihood, per run), mean over seeds"})
        ds["force_tail_exponent_err"] = xr.Variable((), se[0], {"units": "1", AGG_ATTR: "standard error",
                                                                "long_name": "standard error of force_tail_exponent"})
        ds["force_tail_exponent_by_seed"] = xr.Variable("seed", k, {"units": "1", "long_name": "tail exponent, each seed"})
        ds["force_pdf"].attrs.update(tail_exponent=float(mean[0]), tail_exponent_err=float(se[0]),
                                     samples=int(sum(int(r["force_pdf"].attrs.get("samples", 0)) for r in runs)))
    ds["seed_count"] = xr.Variable((), n, {"units": "1", "long_name": "seeds (independent runs) behind the point"})
    seeds = kernel_seeds if kernel_seeds is not None else [json.loads(r.attrs["config"]).get("seed", -1)
                                                         if "config" in r.attrs else -1 for r in runs]
    ds["kernel_seed"] = xr.Variable("seed", np.asarray(seeds, np.int64), {"units": "1", "long_name": "kernel seed of each run"})
    if run_ids is not None:
        ds["seed_run_id"] = xr.Variable("seed", np.asarray(run_ids, dtype=object), {"units": "1", "long_name": "run id of each seed"})
    ds.attrs["seed_count"] = n
    ds.attrs["kernel_seeds"] = json.dumps([int(s) for s in seeds])
    return ds
