"""Evaluating claims: quantity from results, then relation, then verdict."""
from __future__ import annotations

import dataclasses

import numpy as np

from . import experiment
from .model import FAIL, NOT_COMPUTABLE, PASS, NotComputable, Outcome, Scalar, Series
from .quantities import QUANTITIES
from .relations import RELATIONS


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


def evaluate(claim, res, defaults) -> Outcome:
    q = claim["quantity"]
    params = {k: v for k, v in claim["relation"].items() if k != "type"}
    params.setdefault("n_sigma", defaults["n_sigma"])
    try:
        params = resolve(params)
        measured = QUANTITIES[q["name"]](res, **q.get("args", {}))
        j = RELATIONS[claim["relation"]["type"]](measured, **params)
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
    return Outcome(PASS if j.passed else FAIL, j.ours, j.expected, j.detail,
                   _plain(value), _plain(err), details)


def run(claims_doc, res) -> list[dict]:
    out = []
    for c in claims_doc["claims"]:
        o = evaluate(c, res, claims_doc["defaults"])
        rec = {k: c.get(k) for k in ("id", "claim", "figure", "paper", "quantity", "relation",
                                     "tolerance_reason", "note")}
        rec.update(dataclasses.asdict(o))
        out.append(rec)
    return out
