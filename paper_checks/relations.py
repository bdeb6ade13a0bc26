"""Relation types: each judges one measured quantity against what the paper says.

Every relation accepts `n_sigma` = k: each measured number x with standard error σ stands for
the interval x ± kσ, and the relation answers PASS when it holds for every value in the
intervals, FAIL when it holds for none, INCONCLUSIVE when they straddle it
(paper_checks/intervals.py; the interval of each type is defined in paper_checks/README.md).
Relations never see a claim's id: the same judge serves every claim of its type.
"""
from __future__ import annotations

import math

import numpy as np

from .fmt import num, pm
from .intervals import all_of, any_of, sign_state
from .values import FAIL, INCONCLUSIVE, PASS, Judgement, NotComputable, Profile, ProfilePair, Scalar, Series

RELATIONS = {}


def relation(name):
    def register(fn):
        RELATIONS[name] = fn
        return fn
    return register


def _scalar(m) -> Scalar:
    if not isinstance(m, Scalar):
        raise TypeError(f"relation needs a Scalar, got {type(m).__name__}")
    if m.value is None or not math.isfinite(m.value):
        raise NotComputable(f"quantity is not finite ({m.value})")
    return m


def _err(m) -> float:
    e = m.err if m.err is not None and math.isfinite(m.err) else 0.0
    return abs(e)


def _interval(m, k) -> str:
    w = k * _err(m)
    if w == 0:
        return "no error estimate: a point"
    return f"interval [{num(m.value - w)}, {num(m.value + w)}] (± {k:g} SE)"


def _in_range(m, lo, hi, k):
    """lo ≤ x ≤ hi for the whole interval x ± kσ (PASS), for none of it (FAIL), or partly."""
    return all_of([sign_state(m.value - lo, _err(m), k), sign_state(hi - m.value, _err(m), k)])


@relation("close")
def close(m, value, abs_tol=None, rel_tol=None, n_sigma=2.0):
    """|x − value| ≤ tol with tol = abs_tol or rel_tol·|value|: the interval x ± kσ against
    [value − tol, value + tol]."""
    m = _scalar(m)
    if (abs_tol is None) == (rel_tol is None):
        raise ValueError("close needs exactly one of abs_tol, rel_tol")
    tol = abs_tol if abs_tol is not None else rel_tol * abs(value)
    verdict = _in_range(m, value - tol, value + tol, n_sigma)
    tol_txt = f"± {num(abs_tol)}" if abs_tol is not None else f"± {100 * rel_tol:g}%"
    return Judgement(verdict, pm(m.value, m.err), f"{num(value)} {tol_txt}",
                     f"deviation {num(abs(m.value - value))}, allowed {num(tol)}; {_interval(m, n_sigma)}")


@relation("within")
def within(m, lo, hi, n_sigma=2.0):
    """lo ≤ x ≤ hi: the interval x ± kσ against [lo, hi]."""
    m = _scalar(m)
    return Judgement(_in_range(m, lo, hi, n_sigma), pm(m.value, m.err), f"in [{num(lo)}, {num(hi)}]",
                     _interval(m, n_sigma))


@relation("at_most")
def at_most(m, bound, strict=False, n_sigma=2.0):
    """x ≤ bound (x < bound when strict) for the interval x ± kσ."""
    m = _scalar(m)
    return Judgement(sign_state(bound - m.value, _err(m), n_sigma, strict), pm(m.value, m.err),
                     f"{'<' if strict else '≤'} {num(bound)}", _interval(m, n_sigma))


@relation("at_least")
def at_least(m, bound, strict=False, n_sigma=2.0):
    """x ≥ bound (x > bound when strict) for the interval x ± kσ."""
    m = _scalar(m)
    return Judgement(sign_state(m.value - bound, _err(m), n_sigma, strict), pm(m.value, m.err),
                     f"{'>' if strict else '≥'} {num(bound)}", _interval(m, n_sigma))


def _arr(a, like):
    return np.zeros_like(like) if a is None else np.nan_to_num(np.abs(np.asarray(a, float)))


def _sign_options(y, err, k, min_abs):
    """For each point, the signs its interval y ± kσ allows where |y| > min_abs counts:
    +1, −1, and 0 (the interval reaches |y| ≤ min_abs: the point may not count)."""
    w = k * _arr(err, y)
    out = []
    for v, e in zip(y, w):
        opts = set()
        if v + e > min_abs:
            opts.add(1)
        if v - e < -min_abs:
            opts.add(-1)
        if v - e <= min_abs and v + e >= -min_abs:
            opts.add(0)
        out.append(opts)
    return out


def _changes(seq):
    s = [v for v in seq if v != 0]
    return sum(1 for a, b in zip(s[:-1], s[1:]) if a != b)


def _fewest_most_changes(options):
    """Fewest and most sign changes over all sign sequences the options allow. The fewest: the
    sure points alone (a point between two sure ones can only add changes); the most: dynamic
    programming over (last non-zero sign) states."""
    fewest = _changes([next(iter(o)) if len(o) == 1 else 0 for o in options])
    best = {0: 0}   # last non-zero sign (0: none yet) -> most changes so far
    for opts in options:
        new = {}
        for last, c in best.items():
            for o in opts:
                key, add = (last, 0) if o == 0 else (o, int(last != 0 and last != o))
                new[key] = max(new.get(key, -1), c + add)
        best = new
    return fewest, max(best.values())


@relation("sign_changes")
def sign_changes(m, min_count, x_range=None, min_abs=0.0, n_sigma=2.0):
    """y changes sign at least min_count times inside x_range, a point counting only where
    |y| > min_abs. With intervals y ± kσ: PASS if even the fewest changes any sign choice inside
    the intervals allows reach min_count, FAIL if even the most do not."""
    if not isinstance(m, Profile):
        raise TypeError("sign_changes needs a Profile")
    x, y = np.asarray(m.x, float), np.asarray(m.y, float)
    err = None if m.err is None else np.asarray(m.err, float)
    sel = np.isfinite(y)
    if x_range is not None:
        sel &= (x > x_range[0]) & (x < x_range[1])
    x, y = x[sel], y[sel]
    err = None if err is None else err[sel]
    if x.size < 2:
        raise NotComputable(f"fewer than 2 points in {x_range}")
    opts = _sign_options(y, err, n_sigma, min_abs)
    fewest, most = _fewest_most_changes(opts)
    verdict = PASS if fewest >= min_count else FAIL if most < min_count else INCONCLUSIVE
    central = _changes([np.sign(v) if abs(v) > min_abs else 0 for v in y])
    ours = f"{central} sign changes" + (f" ({fewest}–{most} within errors)" if (fewest, most) != (central, central) else "")
    sure = [i for i, o in enumerate(opts) if len(o) == 1 and 0 not in o]
    where = [num(0.5 * (x[a] + x[b])) for a, b in zip(sure[:-1], sure[1:]) if np.sign(y[a]) != np.sign(y[b])]
    return Judgement(verdict, ours, f"≥ {min_count} in {x_range}",
                     f"{len(sure)} points out of the noise; sure changes near x = {', '.join(where) or 'none'}")


def _crossing_ranges(x, d, w):
    """Every first sign change of d that values inside d ± w allow, as the range of x where
    the linear interpolation between the two bracketing points puts the zero. Points whose
    interval holds 0 may be ignored (noise crossings do not count), as may those they hide."""
    n = x.size
    plus = d + w > 0
    minus = d - w < 0
    zero = np.abs(d) <= w
    ranges = []
    for s in (1, -1):
        allow_s = plus if s == 1 else minus
        allow_o = minus if s == 1 else plus
        # before i: each point ignorable or of sign s
        before_ok = np.concatenate([[True], np.cumprod(zero | allow_s).astype(bool)])
        for i in range(n):
            if not (allow_s[i] and before_ok[i]):
                continue
            a_lo = max(0.0, s * d[i] - w[i])
            a_hi = s * d[i] + w[i]
            for j in range(i + 1, n):
                if allow_o[j]:
                    b_lo = max(0.0, -s * d[j] - w[j])
                    b_hi = -s * d[j] + w[j]
                    dx = x[j] - x[i]
                    ranges.append((x[i] + dx * a_lo / (a_lo + b_hi), x[i] + dx * a_hi / (a_hi + b_lo)))
                if not zero[j]:
                    break
    return ranges


@relation("crossing")
def crossing(m, value, tol, x_range=None, n_sigma=2.0):
    """The two curves cross (first sign change of d = y1 − y2, points whose interval d ± kσ holds
    0 being noise that may be ignored) at value ± tol. PASS if every sign choice the intervals
    allow has a first crossing and all of them lie inside [value − tol, value + tol]; FAIL if
    none of them reaches into it (or the curves cannot cross at all)."""
    if not isinstance(m, ProfilePair):
        raise TypeError("crossing needs a ProfilePair")
    x = np.asarray(m.x, float)
    d = np.asarray(m.y1, float) - np.asarray(m.y2, float)
    e1, e2 = _arr(m.err1, d), _arr(m.err2, d)
    if m.err1 is None or m.err2 is None:
        e1 = e2 = np.zeros_like(d)
    sel = np.isfinite(d)
    if x_range is not None:
        sel &= (x >= x_range[0]) & (x <= x_range[1])
    x, d, w = x[sel], d[sel], n_sigma * np.hypot(e1, e2)[sel]
    if x.size < 2:
        raise NotComputable("fewer than 2 common points to look for a crossing")
    ranges = _crossing_ranges(x, d, w)
    lo, hi = value - tol, value + tol
    always = bool(np.any(d - w > 0) and np.any(d + w < 0))   # sure points of both signs
    inside = [a >= lo and b <= hi for a, b in ranges]
    touches = [b >= lo and a <= hi for a, b in ranges]
    verdict = PASS if always and all(inside) else FAIL if not any(touches) else INCONCLUSIVE
    expected = f"cross at {num(value)} ± {num(tol)}"
    if not ranges:
        return Judgement(verdict, "no crossing", expected, f"{m.labels[0]} - {m.labels[1]} keeps its sign")
    a, b = min(r[0] for r in ranges), max(r[1] for r in ranges)
    ours = f"cross at {num(a)}" if math.isclose(a, b) else f"first crossing in [{num(a)}, {num(b)}]"
    return Judgement(verdict, ours, expected,
                     f"first sign change of {m.labels[0]} - {m.labels[1]} that the ± {n_sigma:g} SE "
                     f"intervals allow{'' if always else '; the intervals also allow no crossing'}")


@relation("ordered")
def ordered(m, order, n_sigma=2.0):
    """Successive values increase (or decrease): each step Δ = v[i+1] − v[i] (sign flipped for
    decreasing) must be > 0, its interval Δ ± k·hypot(σ[i], σ[i+1])."""
    if not isinstance(m, Series):
        raise TypeError("ordered needs a Series")
    v = np.asarray(m.values, float)
    e = _arr(m.errs, v) if m.errs is not None else np.zeros_like(v)
    if v.size < 2 or not np.all(np.isfinite(v)):
        raise NotComputable(f"need at least 2 finite values, got {list(v)}")
    steps = np.diff(v) if order == "increasing" else -np.diff(v)
    se = np.hypot(e[1:], e[:-1])
    states = [sign_state(s, es, n_sigma, strict=True) for s, es in zip(steps, se)]
    ours = ", ".join(f"{lab}: {pm(a, b)}" for lab, a, b in zip(m.labels, v, e))
    open_ = [f"{m.labels[i]}→{m.labels[i + 1]}" for i, s in enumerate(states) if s == INCONCLUSIVE]
    wrong = [f"{m.labels[i]}→{m.labels[i + 1]}" for i, s in enumerate(states) if s == FAIL]
    detail = "; ".join(t for t in (f"against the order: {', '.join(wrong)}" if wrong else "",
                                    f"within errors: {', '.join(open_)}" if open_ else "") if t)
    return Judgement(all_of(states), ours, f"{order} in {', '.join(m.labels)}", detail)


def _circular_distance(a, b, period):
    if period is None:
        return abs(a - b)
    d = (a - b) % period
    return min(d, period - d)


def local_maxima(y, period=None):
    """Every local maximum of y with its topographic prominence and the index of the higher of
    the two minima that separate it from higher ground. A periodic curve is tiled three times
    and the middle copy read."""
    from scipy.signal import find_peaks, peak_prominences
    n = len(y)
    yy = np.tile(y, 3) if period is not None else np.asarray(y)
    idx, _ = find_peaks(yy)
    if idx.size == 0:
        return []
    prom, lb, rb = peak_prominences(yy, idx)
    out = []
    for i, p, a, b in zip(idx, prom, lb, rb):
        if period is not None and not (n <= i < 2 * n):
            continue
        base = a if yy[a] >= yy[b] else b
        out.append((int(i) % n, float(p), int(base) % n))
    return sorted(set(out))


def prominent_maxima(y, min_prominence, period=None):
    """Indices of maxima whose prominence is at least min_prominence · (max − min)."""
    thr = min_prominence * float(np.max(y) - np.min(y))
    return [i for i, p, _ in local_maxima(y, period) if p >= thr]


@relation("peaks_at")
def peaks_at(m, positions, tol, period=None, min_prominence=0.1, max_extra=0, n_sigma=2.0):
    """Each expected position has a maximum of y within tol (circular when period is given,
    e.g. 180 for fabric angles), and at most max_extra other maxima exist: 'peaks at 0 and 0.6'
    says these are the modes, and a noisy curve whose many maxima happen to include them does
    not show it. A maximum counts if its prominence p reaches thr = min_prominence · (max − min)
    of the curve. Intervals: each maximum of the central curve has p ± k·hypot(σ at the maximum,
    σ at its base); thr is taken as exact."""
    if not isinstance(m, Profile):
        raise TypeError("peaks_at needs a Profile")
    x, y = np.asarray(m.x, float), np.asarray(m.y, float)
    if x.size < 3 or not np.all(np.isfinite(y)) or np.allclose(y, y[0]):
        raise NotComputable("curve is too short, not finite, or flat")
    err = _arr(m.err, y)
    thr = min_prominence * float(np.max(y) - np.min(y))
    maxima = [(i, p, sign_state(p - thr, math.hypot(err[i], err[b]), n_sigma)) for i, p, b in local_maxima(y, period)]
    near = lambda i, p: _circular_distance(x[i], p, period) <= tol
    states, missing = [], []
    for pos in positions:
        s = any_of([st for i, _, st in maxima if near(i, pos)])
        states.append(s)
        if s != PASS:
            missing.append((pos, s))
    extra = [(i, st) for i, _, st in maxima if not any(near(i, pos) for pos in positions)]
    sure = sum(1 for _, st in extra if st == PASS)
    possible = sum(1 for _, st in extra if st != FAIL)
    states.append(PASS if possible <= max_extra else FAIL if sure > max_extra else INCONCLUSIVE)
    counted = sorted([i for i, _, st in maxima if st != FAIL], key=lambda i: -y[i])
    detail = []
    if missing:
        detail.append("missing: " + ", ".join(num(p) + (" (within errors)" if s == INCONCLUSIVE else "")
                                              for p, s in missing))
    if possible > max_extra:
        detail.append(f"{sure}–{possible} other maxima (allowed {max_extra}): "
                      f"{', '.join(num(x[i]) + ('?' if st == INCONCLUSIVE else '') for i, st in extra if st != FAIL)}"
                      if sure != possible else
                      f"{sure} other maxima (allowed {max_extra}): "
                      f"{', '.join(num(x[i]) for i, st in extra if st == PASS)}")
    return Judgement(all_of(states), f"maxima at {', '.join(num(x[i]) for i in counted[:8]) or 'none'}",
                     f"peaks at {', '.join(num(p) for p in positions)} ± {num(tol)}, "
                     f"≤ {max_extra} others", "; ".join(detail))
