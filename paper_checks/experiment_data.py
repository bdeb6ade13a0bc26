"""Experimental values (data/experiment.csv, format in data/README.md) and the comparison of a
simulated profile with a digitised experimental one."""
from __future__ import annotations

import csv
from functools import lru_cache
from pathlib import Path

import numpy as np

from .values import NotComputable

DEFAULT_CSV = Path(__file__).parent / "data" / "experiment.csv"
COLUMNS = ["id", "quantity", "figure", "x_name", "x", "x_unit", "y", "y_unit", "uncertainty",
           "source", "quote", "method", "digitised_by", "note"]
# how a row's value was obtained: from the paper's words (its `quote`, checked by
# paper_checks.quotes), from another publication (its `source`), from a plot, from a data file
METHODS = ("stated in the paper", "outside source (not in the paper)", "digitised from figure",
           "author's data file")


@lru_cache(maxsize=None)
def load(path=DEFAULT_CSV) -> tuple[dict, ...]:
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        if reader.fieldnames != COLUMNS:
            raise ValueError(f"{path}: columns {reader.fieldnames}, expected {COLUMNS}")
        rows = tuple(reader)
    ids = [r["id"] for r in rows]
    if len(set(ids)) != len(ids):
        raise ValueError(f"{path}: duplicate ids")
    for r in rows:
        if not r["source"] or not r["method"] or not r["digitised_by"]:
            raise ValueError(f"{path}: row {r['id']} lacks provenance")
        if not r["method"].startswith(METHODS):
            raise ValueError(f"{path}: row {r['id']}: method {r['method']!r} is none of {METHODS}")
        if r["method"] == METHODS[0] and not r["quote"]:
            raise ValueError(f"{path}: row {r['id']} is stated in the paper but quotes no words of it")
        if r["method"] == METHODS[1] and (r["quote"] or "Schöllmann" in r["source"]):
            raise ValueError(f"{path}: row {r['id']} is from an outside source: no quote of the paper, "
                             "and the source is that publication")
    return rows


def value(row_id, path=DEFAULT_CSV) -> float:
    for r in load(path):
        if r["id"] == row_id:
            return float(r["y"])
    raise KeyError(f"no experimental value {row_id!r} in {path}")


def curve(quantity, figure, path=DEFAULT_CSV) -> list[dict]:
    return [r for r in load(path) if r["quantity"] == quantity and r["figure"] == str(figure)
            and r["x"] != ""]


def compare_profile(r, y, err, rows):
    """Chi-like distance of a simulated profile from experimental rows (see data/README.md)."""
    if not rows:
        raise NotComputable("no digitised experimental rows")
    if any(row["uncertainty"] == "" for row in rows):
        raise NotComputable("an experimental row has no stated uncertainty")
    xd = np.array([float(row["x"]) for row in rows])
    yd = np.array([float(row["y"]) for row in rows])
    ud = np.array([float(row["uncertainty"]) for row in rows])
    ok = np.isfinite(y)
    r, y = np.asarray(r)[ok], np.asarray(y)[ok]
    inside = (xd >= r.min()) & (xd <= r.max())
    if not np.any(inside):
        raise NotComputable("no experimental point inside the simulated range")
    ys = np.interp(xd[inside], r, y)
    es = np.zeros_like(ys) if err is None else np.interp(xd[inside], r, np.asarray(err)[ok])
    sigma2 = ud[inside] ** 2 + es ** 2
    if np.any(sigma2 <= 0):
        raise NotComputable("zero combined uncertainty")
    return float(np.sqrt(np.mean((ys - yd[inside]) ** 2 / sigma2))), int(inside.sum())
