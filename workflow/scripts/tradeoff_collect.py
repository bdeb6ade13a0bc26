"""Gather the trade-off sweep into results/tradeoff/tradeoff.{json,md} (docs/accuracy.md).

Norms (each of a point's profile against the converged run's at the same seed, on the
reference cell; r in units of d_small from the inner ring, ranges from the config's `norms`):
- vt_log: RMS over the shear zone of log10 v_t(point) - log10 v_t(converged), where both > 0
  (a factor of 10^x between the profiles);
- spin: RMS of s(point) - s(converged) where s oscillates;
- phi: RMS of phi(point) - phi(converged) over the gap.
Noise floor: the same norm between converged runs of different seeds (every pair). A setting is
inside the noise when each of its three norms is at most the largest seed-pair value.
Paper checks: each reference-only claim's quantity at the point against the converged run's,
in units of its seed-to-seed standard deviation (z), and whether the verdict differs.
Cost: CPU seconds of the kernel per simulated second of the whole run (compression,
relaxation, shear), and ns per particle-step, on the machine that ran it.

python3 tradeoff_collect.py --config config/tradeoff.yaml --results results/tradeoff --json OUT --md OUT
"""
from __future__ import annotations

import argparse
import itertools
import json
import platform
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _repo  # noqa: F401,E402
import tradeoff_plan  # noqa: E402
from shearcell_analysis import contract  # noqa: E402

fmt = tradeoff_plan.fmt


def cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


# ---- profiles and norms ----------------------------------------------------------------------

def profiles(point_dir):
    """(r, vt, spin, r_phi, phi) of a point's reduced run."""
    p = Path(point_dir) / "reduced" / f"{Path(point_dir).name}.nc"
    ds = contract.open_dataset(p)
    out = tuple(np.asarray(ds[k].values, float) for k in ("r", "vt_mean", "spin_mean", "r_phi", "phi"))
    ds.close()
    return out


def _in(x, rng):
    return (x >= rng[0]) & (x <= rng[1])


def norms(a, b, ranges):
    """The three norms between profiles a and b (tuples from `profiles`)."""
    r, vt_a, s_a, rp, phi_a = a
    _, vt_b, s_b, _, phi_b = b
    m = _in(r, ranges["vt_log"]) & (vt_a > 0) & (vt_b > 0) & np.isfinite(vt_a) & np.isfinite(vt_b)
    vt = float(np.sqrt(np.mean((np.log10(vt_a[m]) - np.log10(vt_b[m])) ** 2))) if m.any() else None
    m = _in(r, ranges["spin"]) & np.isfinite(s_a) & np.isfinite(s_b)
    sp = float(np.sqrt(np.mean((s_a[m] - s_b[m]) ** 2))) if m.any() else None
    m = _in(rp, ranges["phi"]) & np.isfinite(phi_a) & np.isfinite(phi_b)
    ph = float(np.sqrt(np.mean((phi_a[m] - phi_b[m]) ** 2))) if m.any() else None
    return {"vt_log": vt, "spin": sp, "phi": ph}


def check_values(status):
    """{claim: (array of numbers or None, verdict)}."""
    out = {}
    for cid, c in status.get("checks", {}).items():
        v = c.get("value")
        arr = None
        if v is not None:
            arr = np.atleast_1d(np.asarray([np.nan if x is None else x for x in np.atleast_1d(v)], float))
        out[cid] = (arr, c.get("verdict"))
    return out


# ---- collect -------------------------------------------------------------------------------

def collect(tc, root):
    root = Path(root)
    seeds = tc["cell"]["seeds"]
    conv = tc["converged"]
    out = {"name": tc.get("name", ""), "cpu_model": cpu_model(), "config": tc, "skipped": sorted(tc.get("skip", []))}

    coll = []
    for pid in tradeoff_plan.collision_ids(tc):
        coll.append(json.loads((root / "collision" / f"{pid}.json").read_text()))
    out["collision"] = coll

    gas = []
    for pid in sorted(tradeoff_plan.gas_points(tc)):
        g = json.loads((root / "gas" / f"{pid}.json").read_text())
        g["id"] = pid
        gas.append(g)
    out["gas"] = gas

    def cell_id(i, r, s=seeds[0], suffix=""):
        return f"{i}-{fmt(r)}-seed{s}{suffix}"

    status = {}
    for d in sorted((root / "cell").iterdir()):
        if (d / "status.json").exists():
            status[d.name] = json.loads((d / "status.json").read_text())
    prof = {pid: profiles(root / "cell" / pid) for pid, s in status.items() if s["status"] == "ok"}

    skipped = set(tc.get("skip", []))
    conv_ids = [cell_id(conv["integrator"], conv["tc_over_dt"], s) for s in seeds]
    conv_ids = [c for c in conv_ids if c not in skipped]
    missing = [c for c in conv_ids if c not in prof]
    if missing:
        raise SystemExit(f"tradeoff: the converged runs {missing} did not complete; no reference to measure from")
    ref = conv_ids[0]

    # noise floor: every pair of converged seeds
    pairs = [norms(prof[a], prof[b], tc["norms"]) for a, b in itertools.combinations(conv_ids, 2)]
    floor = {}
    for k in ("vt_log", "spin", "phi"):
        vals = [p[k] for p in pairs if p[k] is not None]
        floor[k] = {"pairs": vals, "mean": float(np.mean(vals)), "min": float(np.min(vals)),
                    "max": float(np.max(vals))}
    # the checks' seed spread
    cv = [check_values(status[c]) for c in conv_ids]
    check_ids = sorted(cv[0])
    spread = {}
    for cid in check_ids:
        arrs = [v[cid][0] for v in cv if cid in v and v[cid][0] is not None]
        if len(arrs) >= 2 and len({a.size for a in arrs}) == 1:
            a = np.vstack(arrs)
            spread[cid] = {"mean": np.nanmean(a, 0).tolist(), "sd": np.nanstd(a, 0, ddof=1).tolist(),
                           "verdicts": [v[cid][1] for v in cv if cid in v]}
    out["noise_floor"] = {"seeds": [int(c.rsplit("seed", 1)[1]) for c in conv_ids], "runs": conv_ids,
                          "norms": floor, "checks": spread}

    ref_checks = check_values(status[ref])
    cells = []
    for pid, s in sorted(status.items()):
        row = {"id": pid, **{k: s.get(k) for k in ("status", "message", "cost", "ns_per_particle_step", "cpu_s",
                                                    "simulated_s", "dt", "tc_over_dt", "n_disks")}}
        parts = pid.split("-")
        row["integrator"], row["ratio"] = parts[0], float(parts[1])
        row["seed"] = int(parts[2][4:])
        row["variant"] = "-".join(parts[3:])
        if s["status"] == "ok":
            row["norms"] = norms(prof[pid], prof[ref], tc["norms"])
            row["inside_noise"] = all(row["norms"][k] is not None and row["norms"][k] <= floor[k]["max"]
                                      for k in floor)
            row["relative"] = {k: (row["norms"][k] / floor[k]["mean"] if row["norms"][k] is not None else None)
                               for k in floor}
            pc = check_values(s)
            z, flips = {}, []
            for cid, sp in spread.items():
                v, verdict = pc.get(cid, (None, None))
                if verdict != ref_checks[cid][1] and verdict is not None:
                    flips.append(cid)
                if v is None or ref_checks[cid][0] is None or v.size != len(sp["sd"]):
                    continue
                sd = np.asarray(sp["sd"], float)
                d = np.abs(v - ref_checks[cid][0])
                with np.errstate(divide="ignore", invalid="ignore"):
                    zz = np.where(sd > 0, d / sd, np.where(d > 0, np.inf, 0.0))
                if np.isfinite(np.nanmax(zz)) or np.isinf(np.nanmax(zz)):
                    z[cid] = float(np.nanmax(zz))
            row["check_z"] = z
            row["check_z_median"] = float(np.median(list(z.values()))) if z else None
            row["verdict_flips"] = flips
            row["trajectory_digest"] = s.get("trajectory_digest")
        cells.append(row)
    out["cell"] = cells

    # neighbour-list variants: bit for bit against the baseline
    b = tc["baseline"]
    base = cell_id(b["integrator"], b["tc_over_dt"])
    base_digest = status.get(base, {}).get("trajectory_digest")
    for row in cells:
        if row["variant"]:
            row["identical_to_baseline"] = bool(base_digest) and row.get("trajectory_digest") == base_digest

    # the cheapest setting inside the noise (main sweep, seed 1)
    main = [r for r in cells if not r["variant"] and r["seed"] == seeds[0] and r["status"] == "ok"]
    inside = sorted((r for r in main if r["inside_noise"]), key=lambda r: r["cost"])
    out["cheapest_inside_noise"] = inside[0]["id"] if inside else None
    per_integrator = {}
    for integ in tc["integrators"]:
        ok = sorted((r for r in main if r["integrator"] == integ and r["inside_noise"]), key=lambda r: r["ratio"])
        per_integrator[integ] = ok[0]["ratio"] if ok else None
    out["least_ratio_inside_noise"] = per_integrator
    return out


# ---- report --------------------------------------------------------------------------------

def g(x, f="{:.3g}"):
    if x is None:
        return "—"
    if isinstance(x, float) and not np.isfinite(x):
        return "∞"
    return f.format(x)


def pct(x):
    return "—" if x is None else f"{100 * x:.2g}%"


def markdown(res):
    tc = res["config"]
    L = [f"# Speed/accuracy trade: {res['name']}", "",
         f"CPU: {res['cpu_model']}. Norms, noise floor and criteria: docs/accuracy.md.", ""]
    L += ["## (a) Head-on collision and elastic gas", "",
          "Largest relative error over 8 contact phases (mean in brackets) against the exact solution of the law;",
          "gas: RMS over seeds of the relative energy drift between the first and last contact-free samples.", ""]
    cases = list(tc["collision"])
    head = "| integrator | t_c/dt | " + " | ".join(f"e_n {c}" for c in cases) + " | t_c (" + cases[0] + ") | gas drift | gas cost |"
    L += [head, "|" + "---|" * (5 + len(cases))]
    gas = {(x["integrator"], float(x["tc_over_dt"])): x for x in res["gas"] if "-skin" not in x["id"] and "-near" not in x["id"]}
    for c in res["collision"]:
        cells = []
        for label in cases:
            p = c["cases"][label]
            cells.append(p["status"] if p["status"] != "ok" else f"{pct(p['e_n_error_max'])} ({pct(p['e_n_error_mean'])})")
        p0 = c["cases"][cases[0]]
        tcell = pct(p0.get("t_c_error_max")) if p0["status"] == "ok" else p0["status"]
        gx = gas.get((c["integrator"], float(c["tc_over_dt"])), {})
        gd = g(gx.get("energy_drift_rms"), "{:.2e}") if gx.get("status") == "ok" else gx.get("status", "—")
        L.append(f"| {c['integrator']} | {fmt(c['tc_over_dt'])} | " + " | ".join(cells) +
                 f" | {tcell} | {gd} | {g(gx.get('cost'))} |")
    nf = res["noise_floor"]["norms"]
    L += ["", "## (b) Reference cell", "",
          "Norms of each profile's difference from the converged run (same seed); the noise floor is the same",
          f"norm between converged runs of different seeds ({len(res['noise_floor']['seeds'])} seeds, every pair).", "",
          "| noise floor | vt_log | spin | phi |", "|---|---|---|---|",
          f"| mean [min, max] | {g(nf['vt_log']['mean'])} [{g(nf['vt_log']['min'])}, {g(nf['vt_log']['max'])}] | "
          f"{g(nf['spin']['mean'])} [{g(nf['spin']['min'])}, {g(nf['spin']['max'])}] | "
          f"{g(nf['phi']['mean'])} [{g(nf['phi']['min'])}, {g(nf['phi']['max'])}] |", "",
          "| point | status | CPU s / s | ns / particle-step | vt_log | spin | phi | inside noise | checks: median z | verdicts changed |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for r in res["cell"]:
        if r["status"] != "ok":
            L.append(f"| {r['id']} | {r['status']}: {r.get('message', '')[:80]} | | | | | | | | |")
            continue
        n = r["norms"]
        extra = " (bit-identical to the baseline)" if r.get("identical_to_baseline") else ""
        L.append(f"| {r['id']}{extra} | ok | {g(r['cost'])} | {g(r['ns_per_particle_step'])} | {g(n['vt_log'])} | "
                 f"{g(n['spin'])} | {g(n['phi'])} | {'yes' if r['inside_noise'] else 'no'} | {g(r['check_z_median'])} | "
                 f"{', '.join(r['verdict_flips']) or '—'} |")
    if res.get("skipped"):
        L += ["", "Left out of this sweep (config `skip`): " + ", ".join(res["skipped"]) + "."]
    L += ["", f"Cheapest setting inside the noise: **{res['cheapest_inside_noise']}**; least t_c/dt inside it per "
          f"integrator: " + ", ".join(f"{k} {g(v, '{:g}')}" for k, v in res["least_ratio_inside_noise"].items()), ""]
    return "\n".join(L) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--config", required=True)
    ap.add_argument("--results", required=True)
    ap.add_argument("--json", required=True)
    ap.add_argument("--md", required=True)
    a = ap.parse_args(argv)
    res = collect(tradeoff_plan.load(a.config), a.results)
    Path(a.json).write_text(json.dumps(res, indent=1, sort_keys=True) + "\n")
    Path(a.md).write_text(markdown(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
