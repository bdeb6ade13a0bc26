"""v_t of a band, block by block (one block per revolution in a long run), seed by seed: does a
slowing end? For config/readings/steady_long.yaml (claim 15, docs/fails.md):

  python3 -m paper_checks.revolutions results/studies/steady_long.nc [--band 0 4] [--band 8 18]

Prints, for each band, the band mean of v_t per block for every seed and their mean, and the
relative change along a straight line (the quantity of the steady_* checks, paper_checks
block_drift) over the first and the second half of the blocks, each with the seeds' standard
error: a transient that ends has a large first and a small second. --observables adds, per
revolution of shear and per seed, the mean torque on the inner ring and the number of contacts,
from the study's reduced runs (results/reduced/<run id>.nc beside results/studies/): the load
the packing carries, which slows with it when the slowing is a relaxation of the packing.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from shearcell_analysis.contract import open_dataset


def band_blocks(ds, lo, hi):
    """(seeds, blocks) band means of vt_block over r in [lo, hi]."""
    da = ds["vt_block_by_seed"] if "vt_block_by_seed" in ds else ds["vt_block"].expand_dims("seed")
    band = da.where((da["r"] >= lo) & (da["r"] <= hi), drop=True)
    return np.asarray(band.mean("r", skipna=True).transpose("seed", "block").values, float)


def line(y):
    """Least-squares slope k of y against block index, its standard error from the scatter about
    the line, and the mean of y (also the steady_* checks' line, paper_checks block_drift)."""
    n = y.size
    b = np.arange(n, dtype=float)
    k, c = np.polyfit(b, y, 1)
    resid = y - (k * b + c)
    s2 = float(np.sum(resid ** 2)) / (n - 2)
    k_err = float(np.sqrt(s2 / np.sum((b - b.mean()) ** 2)))
    return float(k), k_err, float(np.mean(y))


def drift(y):
    """Relative change from the first block to the last along the least-squares line."""
    k, _, mean = line(y)
    return k * (y.size - 1) / abs(mean)


def drift_over_seeds(blocks):
    """Mean over seeds of each seed's drift, and its standard error (None for one seed)."""
    d = np.array([drift(row) for row in blocks])
    se = float(np.std(d, ddof=1) / np.sqrt(d.size)) if d.size > 1 else None
    return float(d.mean()), se


def report(ds, bands):
    lines = []
    t0 = ds["block_start_by_seed"].values[0] if "block_start_by_seed" in ds else None
    for lo, hi in bands:
        blocks = band_blocks(ds, lo, hi)
        n = blocks.shape[1]
        lines.append(f"band r in [{lo:g}, {hi:g}] d_small, {blocks.shape[0]} seeds, {n} blocks")
        if t0 is not None:
            lines.append("  block start (s): " + " ".join(f"{t:.0f}" for t in np.atleast_1d(t0)))
        for k, row in enumerate(blocks):
            lines.append(f"  seed {k}: " + " ".join(f"{v:.4g}" for v in row))
        lines.append("  mean  : " + " ".join(f"{v:.4g}" for v in blocks.mean(0)))
        half = n // 2
        for name, part in (("first half", blocks[:, :n - half]), ("second half", blocks[:, n - half:])):
            if part.shape[1] < 3:
                continue
            m, se = drift_over_seeds(part)
            lines.append(f"  drift over the {name} ({part.shape[1]} blocks): {m:+.3f}"
                         + (f" ± {se:.3f}" if se is not None else " (one seed: no error)"))
    return "\n".join(lines)


OBSERVABLES = (("obs_torque_inner_ring", "torque on the inner ring (N m)"),
               ("obs_n_contacts", "contacts"))


def per_revolution(run, period):
    """Mean of each observable over each whole revolution of shear (time 0 = shear start)."""
    t = np.asarray(run["obs_time"].values, float)
    # the last observation falls up to one interval short of the end of shear
    n = int(np.floor((t.max() + np.median(np.diff(t))) / period + 1e-9))
    out = {}
    for name, _ in OBSERVABLES:
        y = np.asarray(run[name].values, float)
        out[name] = [float(np.mean(y[(t >= k * period) & (t < (k + 1) * period)])) for k in range(n)]
    return out


def observables_report(study_path, ds):
    ids = [rid for point in json.loads(ds.attrs["run_ids"]) for rid in (point if isinstance(point, list) else [point])]
    reduced = Path(study_path).resolve().parent.parent / "reduced"
    omega = abs(float(json.loads(ds.attrs["config"] if "config" in ds.attrs else
                                 open_dataset(reduced / f"{ids[0]}.nc").attrs["config"])["walls"]["inner"]["omega"]))
    period = 2 * np.pi / omega
    lines = [f"per revolution of shear ({period:.1f} s), from {reduced}"]
    for name, label in OBSERVABLES:
        lines.append(f"  {label}:")
        for rid in ids:
            row = per_revolution(open_dataset(reduced / f"{rid}.nc"), period)[name]
            lines.append(f"    {rid}: " + " ".join(f"{v:.3g}" for v in row))
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m paper_checks.revolutions", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study", help="a single-run study file (results/studies/<name>.nc)")
    ap.add_argument("--band", nargs=2, type=float, action="append", metavar=("LO", "HI"),
                    help="r range in small-disk diameters (default: 0 4 and 8 18)")
    ap.add_argument("--observables", action="store_true",
                    help="also the torque on the wheel and the contacts per revolution, per seed")
    a = ap.parse_args(argv)
    ds = open_dataset(a.study)
    print(report(ds, a.band or [(0.0, 4.0), (8.0, 18.0)]))
    if a.observables:
        print(observables_report(a.study, ds))
    return 0


if __name__ == "__main__":
    sys.exit(main())
