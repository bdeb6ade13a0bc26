"""What a quantity function hands to a relation, and what a check ends with."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

PASS = "PASS"
FAIL = "FAIL"
NOT_COMPUTABLE = "NOT COMPUTABLE"


class NotComputable(Exception):
    """An input is missing or degenerate; the message says which and why."""


@dataclass
class Scalar:
    value: float
    err: float = 0.0
    details: dict[str, Any] = field(default_factory=dict)


@dataclass
class Profile:
    """y(x) with an optional standard error per point (None: no error estimate)."""
    x: np.ndarray
    y: np.ndarray
    err: np.ndarray | None = None
    details: dict[str, Any] = field(default_factory=dict)


@dataclass
class ProfilePair:
    """Two curves on one grid, for crossing points."""
    x: np.ndarray
    y1: np.ndarray
    y2: np.ndarray
    err1: np.ndarray | None = None
    err2: np.ndarray | None = None
    labels: tuple[str, str] = ("1", "2")
    details: dict[str, Any] = field(default_factory=dict)


@dataclass
class Series:
    """Values in the order the claim speaks of them (e.g. by increasing mu)."""
    values: list[float]
    errs: list[float]
    labels: list[str]
    details: dict[str, Any] = field(default_factory=dict)


@dataclass
class Judgement:
    passed: bool
    ours: str          # our number as the report shows it, with its error
    expected: str      # the paper's value or relation, with the tolerance
    detail: str = ""


@dataclass
class Outcome:
    verdict: str
    ours: str = ""
    expected: str = ""
    reason: str = ""
    value: Any = None
    err: Any = None
    details: dict[str, Any] = field(default_factory=dict)


def finite(a) -> np.ndarray:
    return np.asarray(a, dtype=float)
