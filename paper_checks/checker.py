"""Evaluating claims: quantity from results, then relation, then verdict.

The verdict is three-valued (paper_checks/intervals.py): PASS, FAIL, or INCONCLUSIVE when the
measured intervals straddle the claim's bound; an INCONCLUSIVE verdict comes with the seed count
that would decide it. Every verdict records the seeds behind the study points it read.
"""
from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np

from . import experiment_data as experiment
from .intervals import seeds_to_decide
from .values import INCONCLUSIVE, NOT_COMPUTABLE, NotComputable, Outcome, Profile, ProfilePair, Scalar, Series
from .quantities import QUANTITIES
from .relations import RELATIONS
from .results import pick

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from shearcell_analysis.ensemble import jackknife_variance  # noqa: E402


def resolve(params):
    """Relation parameters written {experiment: id} take the value from data/experiment.csv;
    a list of them becomes a list of values."""
    def one(v):
        if isinstance(v, dict) and set(v) == {"experiment"}:
            return experiment.value(v["experiment"])
        if isinstance(v, list):
            return [one(x) for x in v]
        return v
    return {k: one(v) for k, v in params.items()}


def _plain(v):
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, np.ndarray):
        return v.tolist()
    return v


class Tracked:
    """Results seen through a quantity function: records which study variables it read, so that
    the verdict can say how many seeds stand behind it. Attributes (config, derived) are
    deterministic and not recorded."""

    def __init__(self, res):
        self._res = res
        self.reads = []     # (study, select, variable)

    def __getattr__(self, name):
        return getattr(self._res, name)

    def var(self, study, name, select=None):
        da = self._res.var(study, name, select)
        self.reads.append((study, dict(select or {}), name))
        return da


def _point_dim(ds):
    """The parameter dim of a study file (the dim of `seed_count`), None for a single run."""
    if "seed_count" not in ds or ds["seed_count"].ndim == 0:
        return None
    return ds["seed_count"].dims[0]


class DropSeed:
    """Results with seed `seed` of one study point left out: each seed-aggregated variable
    (`<name>_by_seed` beside it) of that point is the mean over the other seeds. Everything else,
    errors included, reads as in the full results (the jackknife uses the values only)."""

    def __init__(self, res, study, value, seed):
        self._res, self._study, self._value, self._seed = res, study, value, seed

    def __getattr__(self, name):
        return getattr(self._res, name)

    def var(self, study, name, select=None):
        if study != self._study:
            return self._res.var(study, name, select)
        ds = self._res.study(study)
        by = f"{name}_by_seed"
        if name not in ds or by not in ds or ds[name].attrs.get("seed_aggregate") != "mean over seeds":
            return self._res.var(study, name, select)
        full = ds[by]
        drop = full["seed"] == self._seed
        dim = _point_dim(ds)
        if dim is not None:
            v = float(self._value)
            drop = drop & (abs(full[dim] - v) <= 1e-3 * abs(v) + 1e-12)
        agg = full.where(~drop).mean("seed", skipna=True, keep_attrs=True)
        agg.attrs = dict(ds[name].attrs)
        agg.name = name
        return pick(agg.transpose(*ds[name].dims), select, f"{study}.nc (one seed left out)")


def _strata(res, reads):
    """The study points a quantity read, each with its seed count: (study, value, seeds)."""
    out = {}
    for study, select, _ in reads:
        ds = res.study(study)
        if "seed_count" not in ds:
            continue
        dim = _point_dim(ds)
        if dim is None:
            out[(study, None)] = int(ds["seed_count"])
            continue
        values = [select[dim]] if select and dim in select else list(np.asarray(ds[dim].values, float))
        for v in values:
            sc = pick(ds["seed_count"], {dim: v}, f"{study}.nc")
            out[(study, float(v))] = int(sc)
    return [(st, v, n) for (st, v), n in out.items()]


def _elements(m):
    """The numbers of a measurement, flat, in a fixed order."""
    if isinstance(m, Scalar):
        return np.array([m.value], float)
    if isinstance(m, Series):
        return np.asarray(m.values, float)
    if isinstance(m, Profile):
        return np.asarray(m.y, float)
    if isinstance(m, ProfilePair):
        return np.concatenate([np.asarray(m.y1, float), np.asarray(m.y2, float)])
    raise TypeError(type(m).__name__)


def _with_errors(m, se):
    """The measurement with each error raised to the jackknife's where that is larger."""
    def fmax(prop, jk):
        if prop is None:
            return np.where(np.isfinite(jk), jk, 0.0)
        return np.fmax(np.abs(np.asarray(prop, float)), np.nan_to_num(jk))
    if isinstance(m, Scalar):
        err = float(fmax(m.err or 0.0, se[:1])[0])
        return dataclasses.replace(m, err=err, resolution=m.resolution and err <= abs(m.err or 0.0))
    if isinstance(m, Series):
        return dataclasses.replace(m, errs=list(fmax(m.errs, se)))
    if isinstance(m, Profile):
        return dataclasses.replace(m, err=fmax(m.err, se))
    n = len(m.y1)
    return dataclasses.replace(m, err1=fmax(m.err1, se[:n]), err2=fmax(m.err2, se[n:]))


def seed_jackknife(quantity, res, args, reads, measured):
    """Standard errors of every number of the measurement from the seeds, by the delete-one
    jackknife within each study point read (stratified: points are independent), summed over
    the points: var = Σ_points (N−1)/N Σ_j (θ_−j − mean θ_−j)². None, with the reason, when no
    point has two seeds or leaving a seed out changes the measurement's shape."""
    full = _elements(measured)
    var = np.zeros_like(full)
    used = 0
    for study, value, n in _strata(res, reads):
        if n < 2:
            continue
        drops = []
        for j in range(n):
            try:
                mj = quantity(DropSeed(res, study, value, j), **args)
            except (NotComputable, ZeroDivisionError, np.linalg.LinAlgError) as e:
                # degenerate without one seed; anything else is a bug and propagates
                return None, f"seed jackknife unavailable: leaving seed {j} of {study} out: {e}"
            e = _elements(mj)
            if e.shape != full.shape:
                return None, (f"seed jackknife unavailable: leaving seed {j} of {study} out "
                              f"changes the measurement's shape ({e.shape} vs {full.shape})")
            drops.append(e)
        var += np.nan_to_num(jackknife_variance(full, np.stack(drops)))
        used += 1
    if not used:
        return None, ""
    return np.sqrt(var), ""


def seed_counts(res, reads):
    """Seeds behind each read: the study's `seed_count` at the selected point(s); a variable
    that is not seed-aggregated (no `seed_aggregate` attribute: a snapshot, one run's disks)
    comes from one seed; a study without `seed_count` is one seed."""
    counts = []
    for study, select, name in reads:
        ds = res.study(study)
        if "seed_count" not in ds:
            counts.append(1)
            continue
        if name in ds and "seed_aggregate" not in ds[name].attrs:
            counts.append(1)
            continue
        sc = pick(ds["seed_count"], select, f"{study}.nc") if select else ds["seed_count"]
        counts.extend(int(c) for c in np.atleast_1d(sc.values))
    return counts


@dataclasses.dataclass
class Measurement:
    """A check's measurement with its seed errors, and the relation that judges it:
    judge(m, scale) is the verdict of measurement m with every error interval scaled by `scale`."""
    measured: object
    relation: object
    n_sigma: float
    params: dict
    counts: list
    jk_note: str | None

    def judge(self, m=None, scale=1.0):
        return self.relation(self.measured if m is None else m, n_sigma=self.n_sigma * scale, **self.params)


def measure(claim, res, defaults) -> Measurement:
    """The quantity of a claim from the results, its errors raised to the seed jackknife's.
    Raises NotComputable (and what a degenerate input raises) as the quantity does."""
    q = claim["quantity"]
    rel = RELATIONS[claim["relation"]["type"]]
    params = {k: v for k, v in claim["relation"].items() if k != "type"}
    k = float(params.pop("n_sigma", defaults["n_sigma"]))
    tracked = Tracked(res)
    params = resolve(params)
    quantity = QUANTITIES[q["name"]]
    measured = quantity(tracked, **q.get("args", {}))
    counts = seed_counts(res, tracked.reads)
    se, jk_note = seed_jackknife(quantity, res, q.get("args", {}), tracked.reads, measured)
    if se is not None:
        measured = _with_errors(measured, se)
    return Measurement(measured, rel, k, params, counts, jk_note)


# degenerate input that a quantity did not foresee; reported, never a silent pass
DEGENERATE = (ValueError, KeyError, IndexError, ZeroDivisionError, np.linalg.LinAlgError)


def evaluate(claim, res, defaults) -> Outcome:
    try:
        mm = measure(claim, res, defaults)
        measured, counts, jk_note = mm.measured, mm.counts, mm.jk_note
        j = mm.judge()
        needed = projected = None
        if j.verdict == INCONCLUSIVE and not getattr(measured, "resolution", False):
            n = min(counts) if counts else 1
            needed, projected = seeds_to_decide(lambda s: mm.judge(scale=s).verdict, n)
    except NotComputable as e:
        return Outcome(NOT_COMPUTABLE, reason=str(e))
    except DEGENERATE as e:
        return Outcome(NOT_COMPUTABLE, reason=f"{type(e).__name__}: {e}")
    value = err = None
    if isinstance(measured, Scalar):
        value, err = measured.value, measured.err
    elif isinstance(measured, Series):
        value, err = list(measured.values), list(measured.errs)
    details = _plain(getattr(measured, "details", {}))
    if jk_note:
        details["seed_jackknife"] = jk_note
    seeds = [min(counts), max(counts)] if counts else None
    reason = j.detail
    if jk_note:
        reason = f"{reason}; {jk_note}" if reason else jk_note
    if j.verdict == INCONCLUSIVE:
        n = seeds[0] if seeds else 1
        if getattr(measured, "resolution", False):
            tail = "the interval is a grid's resolution, which seeds do not narrow (a finer grid would)"
        elif needed is None:
            tail = "no seed count decides it (a central value sits on the bound)"
        else:
            tail = (f"about {needed} seeds per point would decide it ({projected} if the central "
                    f"values hold; errors assumed to fall as 1/√seeds from {n})")
        reason = f"{reason}; {tail}" if reason else tail
    return Outcome(j.verdict, j.ours, j.expected, reason, _plain(value), _plain(err), details,
                   seeds=seeds, seeds_to_decide=needed, projected=projected,
                   error_source=error_source(measured, seeds))


def error_source(measured, seeds) -> str:
    if getattr(measured, "resolution", False):
        return "resolution of a grid (half its step)"
    if seeds is None:
        return "deterministic (no seed statistics)"
    return "time blocks of one run" if seeds[1] <= 1 else "seed spread and time blocks"


def run(claims_doc, res) -> list[dict]:
    out = []
    for c in claims_doc["claims"]:
        o = evaluate(c, res, claims_doc["defaults"])
        rec = {k: c.get(k) for k in ("id", "claim", "section", "figure", "paper", "outside", "quantity",
                                     "relation", "tolerance_reason", "note")}
        rec.update(dataclasses.asdict(o))
        out.append(rec)
    return out
