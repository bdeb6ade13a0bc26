"""The values a quantity function hands to a relation (Scalar, Profile, ProfilePair, Series) and what
a check ends with (Judgement, Outcome, the verdicts)."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

PASS = "PASS"
FAIL = "FAIL"
INCONCLUSIVE = "INCONCLUSIVE"     # the interval straddles the bound (paper_checks/README.md)
NOT_COMPUTABLE = "NOT COMPUTABLE"
VERDICTS = (PASS, FAIL, INCONCLUSIVE, NOT_COMPUTABLE)


class NotComputable(Exception):
    """An input is missing or degenerate; the message says which and why."""


@dataclass
class Scalar:
    value: float
    err: float = 0.0
    details: dict[str, Any] = field(default_factory=dict)
    # err is the half-width of a grid bracket (a resolution), not a standard error: more seeds
    # do not narrow it, and claims using it set their own n_sigma (1)
    resolution: bool = False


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
    verdict: str       # PASS, FAIL or INCONCLUSIVE (paper_checks/intervals.py)
    ours: str          # our number as the report shows it, with its error
    expected: str      # the paper's value or relation, with the tolerance
    detail: str = ""

    @property
    def passed(self) -> bool:
        return self.verdict == PASS


@dataclass
class Outcome:
    verdict: str
    ours: str = ""
    expected: str = ""
    reason: str = ""
    value: Any = None
    err: Any = None
    details: dict[str, Any] = field(default_factory=dict)
    seeds: Any = None              # [fewest, most] seeds behind the study points it read; None: not statistical
    seeds_to_decide: Any = None    # INCONCLUSIVE: seeds per point that would decide it (None: not by seeds)
    projected: Any = None          # INCONCLUSIVE: the verdict those seeds would give if central values hold
    error_source: str = ""         # what the standard errors contain
