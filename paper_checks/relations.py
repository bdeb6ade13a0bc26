"""Relation types: each judges one measured quantity against what the paper says.

Every relation accepts `n_sigma`, the number of standard errors by which our statistical error
widens the tolerance (a claim is judged against tolerance + n_sigma * err). Relations never see a
claim's id: the same judge serves every claim of its type.
"""
from __future__ import annotations

import math

import numpy as np

from .fmt import num, pm
from .model import Judgement, NotComputable, Profile, ProfilePair, Scalar, Series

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


def _by_error(ok_central, ok) -> str:
    """Say so when only the error allowance makes a check pass: the report must not read such a
    PASS as a reproduction of the number."""
    return "passes only within the error allowance" if ok and not ok_central else ""


@relation("close")
def close(m, value, abs_tol=None, rel_tol=None, n_sigma=2.0):
    """|ours - value| <= tol + n_sigma * err, tol = abs_tol or rel_tol * |value|."""
    m = _scalar(m)
    if (abs_tol is None) == (rel_tol is None):
        raise ValueError("close needs exactly one of abs_tol, rel_tol")
    tol = abs_tol if abs_tol is not None else rel_tol * abs(value)
    allowed = tol + n_sigma * _err(m)
    dev = abs(m.value - value)
    tol_txt = f"± {num(abs_tol)}" if abs_tol is not None else f"± {100 * rel_tol:g}%"
    note = _by_error(dev <= tol, dev <= allowed)
    return Judgement(dev <= allowed, pm(m.value, m.err), f"{num(value)} {tol_txt}",
                     f"deviation {num(dev)}, allowed {num(allowed)}" + (f"; {note}" if note else ""))


@relation("within")
def within(m, lo, hi, n_sigma=2.0):
    """lo <= ours <= hi, each bound widened by n_sigma * err."""
    m = _scalar(m)
    slack = n_sigma * _err(m)
    ok = (lo - slack) <= m.value <= (hi + slack)
    return Judgement(ok, pm(m.value, m.err), f"in [{num(lo)}, {num(hi)}]",
                     _by_error(lo <= m.value <= hi, ok))


@relation("at_most")
def at_most(m, bound, strict=False, n_sigma=2.0):
    """ours <= bound + n_sigma * err (ours < bound when strict and err is zero)."""
    m = _scalar(m)
    limit = bound + n_sigma * _err(m)
    ok = m.value < limit if strict else m.value <= limit
    central = m.value < bound if strict else m.value <= bound
    return Judgement(ok, pm(m.value, m.err), f"{'<' if strict else '≤'} {num(bound)}",
                     _by_error(central, ok))


@relation("at_least")
def at_least(m, bound, strict=False, n_sigma=2.0):
    """ours >= bound - n_sigma * err."""
    m = _scalar(m)
    limit = bound - n_sigma * _err(m)
    ok = m.value > limit if strict else m.value >= limit
    central = m.value > bound if strict else m.value >= bound
    return Judgement(ok, pm(m.value, m.err), f"{'>' if strict else '≥'} {num(bound)}",
                     _by_error(central, ok))


def _significant_signs(x, y, err, n_sigma, min_abs):
    """Signs of the points that stand out of the noise: |y| > max(min_abs, n_sigma * err)."""
    floor = np.full_like(y, float(min_abs))
    if err is not None:
        floor = np.maximum(floor, n_sigma * np.abs(err))
    keep = np.isfinite(y) & (np.abs(y) > floor)
    return x[keep], np.sign(y[keep])


@relation("sign_changes")
def sign_changes(m, min_count, x_range=None, min_abs=0.0, n_sigma=2.0):
    """y changes sign at least min_count times inside x_range, counting only points that
    stand out of the noise (a wiggle inside the error bar is not a sign change)."""
    if not isinstance(m, Profile):
        raise TypeError("sign_changes needs a Profile")
    x, y = np.asarray(m.x, float), np.asarray(m.y, float)
    err = None if m.err is None else np.asarray(m.err, float)
    if x_range is not None:
        sel = (x > x_range[0]) & (x < x_range[1])
        x, y = x[sel], y[sel]
        err = None if err is None else err[sel]
    if x.size < 2:
        raise NotComputable(f"fewer than 2 points in {x_range}")
    xs, s = _significant_signs(x, y, err, n_sigma, min_abs)
    changes = int(np.count_nonzero(s[1:] != s[:-1])) if s.size > 1 else 0
    where = [num(0.5 * (a + b)) for a, b, p, q in zip(xs[:-1], xs[1:], s[:-1], s[1:]) if p != q]
    return Judgement(changes >= min_count, f"{changes} sign changes",
                     f"≥ {min_count} in {x_range}",
                     f"{s.size} significant points; changes near x = {', '.join(where) or 'none'}")


def first_crossing(x, d, err, n_sigma):
    """x where d first changes sign between significant points, linearly interpolated."""
    xs, s = _significant_signs(x, d, err, n_sigma, 0.0)
    idx = np.flatnonzero(s[1:] != s[:-1])
    if idx.size == 0:
        return None
    i = idx[0]
    xa, xb = xs[i], xs[i + 1]
    da, db = np.interp(xa, x, d), np.interp(xb, x, d)
    return float(xa + (xb - xa) * da / (da - db))


@relation("crossing")
def crossing(m, value, tol, x_range=None, n_sigma=2.0):
    """The two curves cross (first significant sign change of y1 - y2) at value ± tol."""
    if not isinstance(m, ProfilePair):
        raise TypeError("crossing needs a ProfilePair")
    x = np.asarray(m.x, float)
    d = np.asarray(m.y1, float) - np.asarray(m.y2, float)
    err = None
    if m.err1 is not None and m.err2 is not None:
        err = np.hypot(np.asarray(m.err1, float), np.asarray(m.err2, float))
    sel = np.isfinite(d)
    if x_range is not None:
        sel &= (x >= x_range[0]) & (x <= x_range[1])
    x, d = x[sel], d[sel]
    err = None if err is None else err[sel]
    if x.size < 2:
        raise NotComputable("fewer than 2 common points to look for a crossing")
    xc = first_crossing(x, d, err, n_sigma)
    expected = f"cross at {num(value)} ± {num(tol)}"
    if xc is None:
        return Judgement(False, "no crossing", expected, f"{m.labels[0]} - {m.labels[1]} keeps its sign")
    return Judgement(abs(xc - value) <= tol, f"cross at {num(xc)}", expected,
                     f"first significant sign change of {m.labels[0]} - {m.labels[1]}")


@relation("ordered")
def ordered(m, order, significant=False, n_sigma=2.0):
    """Successive values increase (or decrease). With significant, each step must exceed
    n_sigma combined errors; without, central values decide and errors are only reported."""
    if not isinstance(m, Series):
        raise TypeError("ordered needs a Series")
    v = np.asarray(m.values, float)
    e = np.asarray(m.errs, float) if m.errs is not None else np.zeros_like(v)
    if v.size < 2 or not np.all(np.isfinite(v)):
        raise NotComputable(f"need at least 2 finite values, got {list(v)}")
    steps = np.diff(v) if order == "increasing" else -np.diff(v)
    need = n_sigma * np.hypot(e[1:], e[:-1]) if significant else np.zeros_like(steps)
    ok = bool(np.all(steps > need))
    ours = ", ".join(f"{lab}: {pm(a, b)}" for lab, a, b in zip(m.labels, v, e))
    rule = f"{order}{' (each step > ' + str(n_sigma) + ' σ)' if significant else ''}"
    return Judgement(ok, ours, f"{rule} in {', '.join(m.labels)}")


def _circular_distance(a, b, period):
    if period is None:
        return abs(a - b)
    d = (a - b) % period
    return min(d, period - d)


def prominent_maxima(y, min_prominence, period=None):
    """Indices of maxima that rise at least min_prominence * (max - min) above the higher of
    the two minima separating them from higher ground (topographic prominence), so that the
    wiggles of a noisy histogram do not count as peaks. A periodic curve is tiled three times
    and the middle copy read."""
    from scipy.signal import find_peaks
    n = len(y)
    thr = min_prominence * float(np.max(y) - np.min(y))
    if period is None:
        idx, _ = find_peaks(y, prominence=thr if thr > 0 else None)
        return list(idx)
    idx, _ = find_peaks(np.tile(y, 3), prominence=thr if thr > 0 else None)
    return sorted({int(i) - n for i in idx if n <= i < 2 * n})


@relation("peaks_at")
def peaks_at(m, positions, tol, period=None, min_prominence=0.1, max_extra=0, n_sigma=2.0):
    """Each expected position has a maximum of y within tol (circular when period is given,
    e.g. 180 for fabric angles), and at most max_extra other maxima exist: 'peaks at 0 and 0.6'
    says these are the modes, and a noisy curve whose many maxima happen to include them does
    not show it. A maximum counts only if its prominence is at least min_prominence of the
    curve's full range (see prominent_maxima)."""
    if not isinstance(m, Profile):
        raise TypeError("peaks_at needs a Profile")
    x, y = np.asarray(m.x, float), np.asarray(m.y, float)
    if x.size < 3 or not np.all(np.isfinite(y)) or np.allclose(y, y[0]):
        raise NotComputable("curve is too short, not finite, or flat")
    peaks = prominent_maxima(y, min_prominence, period)
    missing = [p for p in positions
               if not any(_circular_distance(x[i], p, period) <= tol for i in peaks)]
    extra = [i for i in peaks
             if not any(_circular_distance(x[i], p, period) <= tol for p in positions)]
    listed = ", ".join(num(x[i]) for i in sorted(peaks, key=lambda i: -y[i])[:8])
    detail = []
    if missing:
        detail.append(f"missing: {', '.join(num(p) for p in missing)}")
    if len(extra) > max_extra:
        detail.append(f"{len(extra)} other maxima (allowed {max_extra}): "
                      f"{', '.join(num(x[i]) for i in extra[:8])}")
    return Judgement(not missing and len(extra) <= max_extra, f"maxima at {listed or 'none'}",
                     f"peaks at {', '.join(num(p) for p in positions)} ± {num(tol)}, "
                     f"≤ {max_extra} others", "; ".join(detail))
