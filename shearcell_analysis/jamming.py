"""The jamming scan: does the paper's protocol leave a load-bearing packing, after compression
and through revolution 2 of shear, outside the shear zone? (docs/jammed.md: the rule, its
numbers and why they are those.)

A scan run is the reference cell filled to one geometric packing fraction with one seed. Its
compressed state (/scene/compressed_position) and each of its snapshots is one packing state
(packing_state.state, contacts from overlaps); a state passes the criterion when the disks
outside the shear zone are load-bearing, with an isostatic backbone, and the outer ring is
loaded. A seed passes at a packing fraction when every state it has passes. The calibrated
packing fraction is the smallest of the grid at which every seed passes and every larger one
of the grid passes too.
"""
from __future__ import annotations

import numpy as np

from . import packing_state

# the criterion's keys (config readings.jamming.criterion): what a state must reach
CRITERION_KEYS = ("r_min", "load_fraction", "z_backbone", "load_outer")
# the numbers of a state the scan reports, per state and as min/mean over a seed's snapshots
STATE_NUMBERS = ("Z", "load_fraction", "outside_Z", "outside_load_fraction", "outside_Z_backbone",
                 "no_contact_fraction", "load_outer", "load_inner")


def state_passes(st, criterion):
    """True when one packing state meets the criterion (docs/jammed.md, items 1-3)."""
    return bool(st["outside_load_fraction"] >= criterion["load_fraction"]
                and st["outside_Z_backbone"] >= criterion["z_backbone"]
                and st["load_outer"] >= criterion["load_outer"])


def run_states(run, criterion, start=None):
    """The compressed state and the state of every snapshot at or after `start` (s after the
    start of shear; None: no snapshots) of one run file (contract.Run)."""
    k_n = float(run.config["contact"]["k_n"])
    r_min = float(criterion["r_min"])
    out = {"compressed": packing_state.state(run.scene["compressed_position"], run.radius, run.walls, k_n,
                                             run.d_small, outside=r_min), "sheared": []}
    if start is not None:
        w_in, w_out = float(run.walls["inner"]["omega"]), float(run.walls["outer"]["omega"])
        for k in np.flatnonzero(run.time >= float(start) - 1e-9):
            t = float(run.time[k])
            out["sheared"].append(packing_state.state(run.position[k], run.radius, run.walls, k_n, run.d_small,
                                                      (w_in * t, w_out * t), outside=r_min))
    return out


def seed_row(states, criterion, **labels):
    """One scan run as a row: its labels (mu, phi, seed, disks ...), the compressed state's
    numbers, the min and mean of each number over its sheared snapshots, and its verdicts."""
    row = dict(labels)
    rest = states["compressed"]
    row["rest"] = {k: rest[k] for k in STATE_NUMBERS}
    row["rest_passes"] = state_passes(rest, criterion)
    sheared = states["sheared"]
    row["snapshots"] = len(sheared)
    if sheared:
        row["sheared_min"] = {k: float(min(s[k] for s in sheared)) for k in STATE_NUMBERS}
        row["sheared_mean"] = {k: float(np.mean([s[k] for s in sheared])) for k in STATE_NUMBERS}
        row["sheared_passes"] = row["rest_passes"] and all(state_passes(s, criterion) for s in sheared)
    return row


def _mean_se(values):
    v = np.asarray(values, float)
    se = float(v.std(ddof=1) / np.sqrt(v.size)) if v.size > 1 else float("nan")
    return float(v.mean()), se


def onset(phis, passes):
    """The smallest phi of the grid from which every phi passes (None if the largest fails)."""
    order = np.argsort(phis)
    found = None
    for k in order[::-1]:
        if not passes[k]:
            break
        found = float(phis[k])
    return found


def summarise(rows, calibrate_mu):
    """Per (mu, phi): seeds, mean and SE of every number at rest and sheared, the seeds that pass;
    per mu and phase: the onset phi of each seed and their mean (phi_J with its seed error);
    and the calibrated point: the smallest phi from which every seed passes sheared (the rule)."""
    points = {}
    for r in rows:
        points.setdefault((float(r["mu"]), float(r["phi"])), []).append(r)
    table = []
    for (mu, phi), rs in sorted(points.items(), key=lambda kv: (-kv[0][0], kv[0][1])):
        entry = {"mu": mu, "phi": phi, "seeds": len(rs), "disks": sorted({int(r["disks"]) for r in rs}),
                 "phi_geometric": float(np.mean([r["phi_geometric"] for r in rs])),
                 "rest": {k: _mean_se([r["rest"][k] for r in rs]) for k in STATE_NUMBERS},
                 "rest_passing": int(sum(r["rest_passes"] for r in rs))}
        if all("sheared_min" in r for r in rs):
            entry["sheared_min"] = {k: _mean_se([r["sheared_min"][k] for r in rs]) for k in STATE_NUMBERS}
            entry["sheared_mean"] = {k: _mean_se([r["sheared_mean"][k] for r in rs]) for k in STATE_NUMBERS}
            entry["sheared_passing"] = int(sum(r["sheared_passes"] for r in rs))
        table.append(entry)
    onsets = []
    for mu in sorted({e["mu"] for e in table}, reverse=True):
        for phase in ("rest", "sheared"):
            key = f"{phase}_passes"
            seeds = sorted({r["seed"] for r in rows if float(r["mu"]) == mu and key in r})
            if not seeds:
                continue
            per_seed = {}
            for s in seeds:
                rs = [r for r in rows if float(r["mu"]) == mu and r["seed"] == s and key in r]
                per_seed[s] = onset(np.array([r["phi"] for r in rs]), [r[key] for r in rs])
            found = [v for v in per_seed.values() if v is not None]
            mean, se = _mean_se(found) if found else (None, None)
            onsets.append({"mu": mu, "phase": phase, "per_seed": per_seed, "phi_J": mean, "phi_J_se": se,
                           "seeds_without_onset": len(seeds) - len(found)})
    calib = None
    cand = [e for e in table if e["mu"] == float(calibrate_mu) and "sheared_passing" in e]
    if cand:
        phis = np.array([e["phi"] for e in cand])
        all_pass = [e["sheared_passing"] == e["seeds"] for e in cand]
        at = onset(phis, all_pass)
        if at is not None:
            e = next(e for e in cand if e["phi"] == at)
            calib = {"mu": float(calibrate_mu), "phi": at, "phi_geometric": e["phi_geometric"],
                     "disks": e["disks"], "seeds": e["seeds"]}
    return {"points": table, "onsets": onsets, "calibrated": calib}
