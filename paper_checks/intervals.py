"""Three-valued verdicts from intervals (definitions: paper_checks/README.md, docs/statistics.md).

Every measured number x with standard error σ stands for the interval [x − kσ, x + kσ], k =
`n_sigma` (claims.yaml `defaults.n_sigma`, 2). A check PASSES when its relation holds for every
value inside the intervals of its inputs, FAILS when it holds for none of them, and is
INCONCLUSIVE when the intervals straddle it. A number without an error estimate is a point.

The number of seeds that would decide an INCONCLUSIVE check assumes that the central values stay
where they are and that every standard error falls as 1/√seeds: with n seeds now, n' seeds scale
the errors by √(n/n'). `seeds_to_decide` scans n' upwards for the first decided verdict.
"""
from __future__ import annotations

import math

from .values import FAIL, INCONCLUSIVE, PASS

# the largest seed count the projection looks at; beyond it a check is "not decidable by seeds"
MAX_SEEDS = 10 ** 6


def _width(sigma, k) -> float:
    if sigma is None:
        return 0.0
    s = abs(float(sigma))
    return k * s if math.isfinite(s) else 0.0


def sign_state(m, sigma, k, strict=False) -> str:
    """State of the condition `m ≥ 0` (`m > 0` when strict) for m ± kσ:
    PASS if it holds over the whole interval, FAIL if nowhere, INCONCLUSIVE otherwise."""
    w = _width(sigma, k)
    lo, hi = m - w, m + w
    if (lo > 0) if strict else (lo >= 0):
        return PASS
    if (hi <= 0) if strict else (hi < 0):
        return FAIL
    return INCONCLUSIVE


def all_of(states) -> str:
    """Conjunction: FAIL if any part fails for sure, PASS if all pass for sure."""
    states = list(states)
    if any(s == FAIL for s in states):
        return FAIL
    if all(s == PASS for s in states):
        return PASS
    return INCONCLUSIVE


def any_of(states) -> str:
    """Disjunction: PASS if any part passes for sure, FAIL if all fail for sure (or none exist)."""
    states = list(states)
    if any(s == PASS for s in states):
        return PASS
    if all(s == FAIL for s in states):
        return FAIL
    return INCONCLUSIVE


def _candidates(n):
    """n + 1, n + 2, … exhaustively up to 256 seeds, then about 2% steps up to MAX_SEEDS."""
    m = n + 1
    while m <= max(256, n + 1):
        yield m
        m += 1
    while m <= MAX_SEEDS:
        yield m
        m = int(math.ceil(m * 1.02))


def seeds_to_decide(verdict_at, n):
    """Smallest seed count n' > n at which verdict_at(scale) is no longer INCONCLUSIVE, with
    scale = √(n / n') the factor on every standard error; (n', verdict) or (None, None)."""
    n = max(int(n), 1)
    for m in _candidates(n):
        v = verdict_at(math.sqrt(n / m))
        if v != INCONCLUSIVE:
            return m, v
    return None, None
