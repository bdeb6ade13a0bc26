"""Evaluating claims: quantity from results, then relation, then verdict.

The verdict is three-valued (paper_checks/intervals.py): PASS, FAIL, or INCONCLUSIVE when the
measured intervals straddle the claim's bound; an INCONCLUSIVE verdict comes with the seed count
that would decide it. Every verdict records the seeds behind the study points it read.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from . import experiment
from .intervals import seeds_to_decide
from .model import INCONCLUSIVE, NOT_COMPUTABLE, NotComputable, Outcome, Scalar, Series
from .quantities import QUANTITIES
from .relations import RELATIONS
from .results import pick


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


def evaluate(claim, res, defaults) -> Outcome:
    q = claim["quantity"]
    rel = RELATIONS[claim["relation"]["type"]]
    params = {k: v for k, v in claim["relation"].items() if k != "type"}
    k = float(params.pop("n_sigma", defaults["n_sigma"]))
    tracked = Tracked(res)
    try:
        params = resolve(params)
        measured = QUANTITIES[q["name"]](tracked, **q.get("args", {}))
        counts = seed_counts(res, tracked.reads)
        j = rel(measured, n_sigma=k, **params)
        needed = projected = None
        if j.verdict == INCONCLUSIVE and not getattr(measured, "resolution", False):
            n = min(counts) if counts else 1
            needed, projected = seeds_to_decide(lambda s: rel(measured, n_sigma=k * s, **params).verdict, n)
    except NotComputable as e:
        return Outcome(NOT_COMPUTABLE, reason=str(e))
    except (ValueError, KeyError, IndexError, ZeroDivisionError, np.linalg.LinAlgError) as e:
        # degenerate input that a quantity did not foresee; reported, never a silent pass
        return Outcome(NOT_COMPUTABLE, reason=f"{type(e).__name__}: {e}")
    value = err = None
    if isinstance(measured, Scalar):
        value, err = measured.value, measured.err
    elif isinstance(measured, Series):
        value, err = list(measured.values), list(measured.errs)
    details = _plain(getattr(measured, "details", {}))
    seeds = [min(counts), max(counts)] if counts else None
    reason = j.detail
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
        rec = {k: c.get(k) for k in ("id", "claim", "figure", "paper", "quantity", "relation",
                                     "tolerance_reason", "note")}
        rec.update(dataclasses.asdict(o))
        out.append(rec)
    return out
