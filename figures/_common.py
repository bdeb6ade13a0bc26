"""Plotting helpers shared by the figure scripts: CLI, study access, axes, saving.

Each figNN_<slug>.py reads study NetCDF files only and writes <out>.pdf and <out>.png; its
module docstring's first line is the caption the results page shows. The files are read through
shearcell_analysis.contract, the one reader of docs/data-format.md.
"""
import argparse
import json
import os
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from shearcell_analysis import contract  # noqa: E402
from shearcell_analysis.contract import config_of, walls_of  # noqa: E402 (for the scripts)

__all__ = ["R_LABEL", "REST_FLOOR", "contract", "config_of", "walls_of", "parse", "save", "label", "param_dim", "positive",
           "profile_lines", "profile_figure", "disks", "rings", "paper_figure"]

R_LABEL = r"$r = (r' - R_{\rm in}) / d_{\rm small}$"


def parse(description):
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--study", action="append", default=[], metavar="NAME=PATH",
                   help="a study file (results/studies/NAME.nc)")
    p.add_argument("--options", default="{}", help="figure options (JSON, config key figures)")
    p.add_argument("--out", required=True, help="output stem: writes STEM.pdf and STEM.png")
    a = p.parse_args()
    studies = {}
    for item in a.study:
        name, path = item.split("=", 1)
        studies[name] = contract.open_dataset(path)
    return studies, json.loads(a.options), a.out


def paper_figure(key):
    """What the paper's figure `key` draws (its scale, its curves), from the `figures` table of
    paper_checks/claims.yaml: the checks read the figure as drawn from the same entry."""
    import yaml
    path = Path(__file__).resolve().parent.parent / "paper_checks" / "claims.yaml"
    with open(path, encoding="utf-8") as f:
        return yaml.safe_load(f)["figures"][key]


def save(fig, stem):
    """STEM.pdf and STEM.png, each written under a temporary name and renamed, so that a killed
    job never leaves a figure that looks complete."""
    for ext, kw in (("pdf", {}), ("png", {"dpi": 150})):
        tmp = f"{stem}.partial.{ext}"
        fig.savefig(tmp, **kw)
        os.replace(tmp, f"{stem}.{ext}")
    plt.close(fig)


def label(da, fallback=""):
    name = da.attrs.get("long_name", fallback or da.name)
    units = da.attrs.get("units", "1")
    return name if units in ("1", "") else f"{name} ({units})"


def param_dim(ds):
    """The parameter dim of a multi-run study (None for a single run), as the file states it."""
    return contract.parameter_dim(ds)


# Below this a normalised velocity means "at rest" (bottom friction stops disks exactly, leaving
# 1e-200-ish round-off): such points would stretch a log axis over hundreds of decades.
REST_FLOOR = 1e-8


def positive(y):
    """Semilog axes cannot show v_t <= 0 (far-field noise) or resting disks: mask them."""
    y = np.asarray(y, float)
    return np.where(y > REST_FLOOR, y, np.nan)


def seeds_of(ds, select=None):
    """Seeds behind a study point (docs/data-format.md §3; 1 for a file without seeds)."""
    if "seed_count" not in ds:
        return 1
    sc = ds["seed_count"]
    if select:
        sc = sc.sel(select)
    return int(np.min(sc.values))


def seeds_label(ds, select=None):
    n = seeds_of(ds, select)
    return f"{n} seed{'s' if n != 1 else ''}"


def band(ax, x, y, err, semilog=False, color=None, alpha=0.25):
    """The uncertainty band y ± err (one standard error: seed spread and time blocks,
    docs/statistics.md) behind a curve; nothing where err is missing."""
    if err is None:
        return
    y, err = np.asarray(y, float), np.asarray(err, float)
    lo, hi = y - err, y + err
    if semilog:
        lo, hi = np.where(lo > REST_FLOOR, lo, REST_FLOOR), positive(hi)
    ok = np.isfinite(lo) & np.isfinite(hi)
    if ok.any():
        ax.fill_between(np.asarray(x, float), np.where(ok, lo, np.nan), np.where(ok, hi, np.nan),
                        color=color, alpha=alpha, lw=0)


def _err_of(ds, var, select=None):
    name = f"{var}_err"
    if name not in ds:
        return None
    e = ds[name]
    return (e.sel(select) if select else e).values


def profile_lines(ax, ds, var, values=None, semilog=False, fmt="{:g}", **kw):
    """One line of ds[var] vs r per parameter value (or one line for a single run), each with
    its band of ± one standard error where the file has `<var>_err`."""
    dim = param_dim(ds)
    if dim is None:
        y = ds[var].values
        (line,) = ax.plot(ds["r"], positive(y) if semilog else y, "o-", ms=3, label=seeds_label(ds), **kw)
        band(ax, ds["r"], y, _err_of(ds, var), semilog, line.get_color())
        ax.legend(fontsize=8)
    else:
        for v in ds[dim].values:
            if values is not None and not np.any(np.isclose(v, values)):
                continue
            y = ds[var].sel({dim: v}).values
            shown = positive(y) if semilog else y
            at_rest = semilog and not np.isfinite(shown).any()
            (line,) = ax.plot(ds["r"], shown, "o-", ms=3,
                              label=f"{dim} = {fmt.format(v)} ({seeds_label(ds, {dim: v})})"
                              + (f" (at rest: all < {REST_FLOOR:g})" if at_rest else ""), **kw)
            band(ax, ds["r"], y, _err_of(ds, var, {dim: v}), semilog, line.get_color())
        ax.legend(fontsize=8)
    if semilog:
        ax.set_yscale("log")
    ax.set_xlabel(R_LABEL)
    ax.set_ylabel(label(ds[var]))
    return ax


def profile_figure(ds, var, stem, semilog=False, values=None, title=None, note=None):
    fig, ax = plt.subplots(figsize=(5, 3.8), constrained_layout=True)
    profile_lines(ax, ds, var, values=values, semilog=semilog)
    if title:
        ax.set_title(title, fontsize=10)
    if note:
        ax.text(0.98, 0.97, note, transform=ax.transAxes, ha="right", va="top", fontsize=7, color="0.4")
    if f"{var}_err" in ds:
        ax.text(0.01, 0.01, "bands: ± 1 standard error (seed spread and time blocks)", transform=ax.transAxes,
                ha="left", va="bottom", fontsize=6, color="0.4")
    save(fig, stem)


def disks(ax, x, y, radius, color=None, cmap=None, norm=None, **kw):
    """Disks drawn at true size (data units)."""
    from matplotlib.collections import EllipseCollection
    d = 2 * np.asarray(radius)
    col = EllipseCollection(d, d, np.zeros_like(d), units="xy", offsets=np.column_stack([x, y]),
                            offset_transform=ax.transData, cmap=cmap, norm=norm, **kw)
    if color is not None and cmap is not None:
        col.set_array(np.asarray(color))
    elif color is not None:
        col.set_facecolor(color)
    ax.add_collection(col)
    return col


def rings(ax, walls, bumps=True, color="k"):
    """Both rings, with their bumps at t = 0 (angles from bump_count, evenly spaced)."""
    from matplotlib.patches import Circle
    for name in ("inner", "outer"):
        w = walls[name]
        ax.add_patch(Circle((0, 0), w["radius"], fill=False, color=color, lw=0.8))
        nb = int(w.get("bump_count") or round(2 * np.pi * w["radius"] / w.get("bump_spacing", 0.005)))
        br = w.get("bump_radius", 0.0)
        if bumps and nb and br > 0:
            th = np.asarray(w.get("bump_angle0", np.arange(nb) * 2 * np.pi / nb))
            rc = w["radius"] + w.get("bump_offset", 0.0)
            disks(ax, rc * np.cos(th), rc * np.sin(th), np.full(th.size, br), color="0.3")
    R = walls["outer"]["radius"] * 1.05
    ax.set_xlim(-R, R)
    ax.set_ylim(-R, R)
    ax.set_aspect("equal")
