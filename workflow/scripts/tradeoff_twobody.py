"""The trade-off's small verification scenes (docs/accuracy.md, part a).

1. Head-on collision of two small disks: measured restitution e_n and contact time t_c
   against the exact solution of the normal law in use, solved here independently of the
   kernel (an ODE integration with event detection, `exact_collision`). The error of a
   discontinuous law depends on where, within a step, the contact starts; one kernel run
   holds PHASES pairs whose first touch falls at evenly spaced fractions of a step, and the
   error reported is the largest over them (and their mean).
2. An elastic, frictionless gas in a smooth ring (gamma_n = 0, mu = 0): the relative drift
   of the total energy between the first and the last contact-free sample, where the energy
   is all kinetic and so carries no O(dt^2) contact term.

Library functions plus a command line:
  python3 tradeoff_twobody.py collision --kernel K --integrator verlet --tc-over-dt 60 \
      [--e-n 0.3 | --gamma-n 0.19] [--law paper] --work DIR --out point.json
  python3 tradeoff_twobody.py gas --kernel K --integrator verlet --tc-over-dt 60 \
      [--skin S] [--near-skin S] --work DIR --out point.json
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _repo  # noqa: F401,E402  (puts the repository root on sys.path)
import tradeoff_kernel as tk  # noqa: E402
from shearcell_analysis.contract import read_run  # noqa: E402

SMALL_RADIUS = 7.42e-3 / 2
SMALL_MASS = 0.0036 / 9.81       # m = G/g, the kernel's default mass model
PHASES = 8                       # contact-start phases within a step, per collision run
V0 = 0.01                        # m/s, each disk (the inner ring's speed in the paper's cell)


# ---- the exact head-on collision ----------------------------------------------------------

def exact_collision(k_n: float, gamma_n: float, m_eff: float, law: str = "paper", v0: float = 1.0):
    """t_c and e_n of m x'' = -f(x, x') from x = 0, x' = v0 until x returns to 0.

    f = k x + gamma x' while that is >= 0; where it would attract, the paper's law keeps
    only k x (the dashpot is dropped) and the clamp law sets f = 0. Valid above critical
    damping too. Returns (t_c, e_n, t_switch) with t_switch the instant the dashpot drops
    (inf if it never does before the contact ends).
    """
    if law not in ("paper", "clamp"):
        raise ValueError(f"law: {law!r}")
    t_scale = math.sqrt(m_eff / k_n)
    tol = dict(rtol=1e-12, atol=1e-15 * v0 * t_scale, method="DOP853", max_step=t_scale / 20)

    def damped(t, s):
        return [s[1], -(k_n * s[0] + gamma_n * s[1]) / m_eff]

    def force_zero(t, s):
        return k_n * s[0] + gamma_n * s[1]
    force_zero.terminal, force_zero.direction = True, -1

    def closed(t, s):
        return s[0]
    closed.terminal, closed.direction = True, -1

    # A tiny start past x = 0 so that the closing event does not fire at t = 0.
    h = 1e-9 * t_scale
    s0 = [v0 * h, v0 - gamma_n / m_eff * v0 * h]
    a = solve_ivp(damped, (h, 100 * t_scale), s0, events=[force_zero, closed], **tol)
    if a.t_events[1].size:
        return float(a.t_events[1][0]), float(-a.y_events[1][0][1] / v0), math.inf
    if not a.t_events[0].size:
        raise RuntimeError("the collision did not end")
    t1, (x1, xd1) = float(a.t_events[0][0]), a.y_events[0][0]
    if law == "clamp":
        return t1 + x1 / -xd1, float(-xd1 / v0), t1

    def spring(t, s):
        return [s[1], -k_n * s[0] / m_eff]
    b = solve_ivp(spring, (t1, t1 + 100 * t_scale), [x1, xd1], events=[closed], **tol)
    return float(b.t_events[0][0]), float(-b.y_events[0][0][1] / v0), t1


def gamma_for_restitution(k_n: float, e_n: float, m_eff: float) -> float:
    """The paper's formula e_n = exp(-eta t_c), as the kernel's contact.e_n reads it."""
    l = math.log(e_n)
    return 2 * m_eff * (-l * math.sqrt(k_n / m_eff) / math.sqrt(math.pi ** 2 + l * l))


# ---- head-on collisions in the kernel -------------------------------------------------------

def collision_config(integrator: str, tc_over_dt: float, dt: float | None = None, *, e_n=None, gamma_n=None,
                     law="paper", phases=PHASES, t_c_guess=2.5e-3) -> dict:
    """PHASES head-on pairs, 5 cm apart; pair p first touches at (5 + p / PHASES) dt.

    dt is the kernel's (from `validate` of the same config without `dt`); None gives the
    config to validate.
    """
    contact = {"normal_law": law, "tangential_law": "none"}
    if e_n is not None:
        contact["e_n"] = e_n
    if gamma_n is not None:
        contact["gamma_n"] = gamma_n
    step = dt if dt is not None else t_c_guess / tc_over_dt
    particles = []
    for p in range(phases):
        gap = 2 * V0 * (5 + p / phases) * step     # total gap, closed at 2 V0
        x = SMALL_RADIUS + gap / 2
        y = 0.05 * p
        particles += [{"position": [-x, y], "velocity": [V0, 0.0], "radius": SMALL_RADIUS},
                      {"position": [x, y], "velocity": [-V0, 0.0], "radius": SMALL_RADIUS}]
    # Long enough for the slowest contact (t_c_exact <= 3 t_c here) plus the approach.
    count = int(math.ceil(7 + 3 * tc_over_dt)) + 2
    duration = (count - 1) * step
    cfg = {"scene": "particles", "particles": particles, "contact": contact,
           "numerics": {"tc_over_dt": tc_over_dt, "integrator": integrator},
           "protocol": {"shear_time": duration},
           "output": {"snapshots": {"start": 0.0, "interval": step, "count": count},
                      "observables_interval": duration, "progress_interval": 1e6}}
    return cfg


def crossings(overlap: np.ndarray, dt: float):
    """Interpolated instants where the overlap turns positive, then back to <= 0."""
    t_in = t_out = None
    for k in range(1, overlap.size):
        a, b = overlap[k - 1], overlap[k]
        if t_in is None and a <= 0 < b:
            t_in = (k - 1 + -a / (b - a)) * dt
        elif t_in is not None and a > 0 >= b:
            t_out = (k - 1 + a / (a - b)) * dt
            break
    return t_in, t_out


def measure_collisions(run, dt: float):
    """Per pair: (t_c, e_n) from positions at every step and the final velocities."""
    pos, vel = run.position, run.velocity
    out = []
    for p in range(pos.shape[1] // 2):
        i, j = 2 * p, 2 * p + 1
        d = np.linalg.norm(pos[:, j] - pos[:, i], axis=1)
        overlap = run.radius[i] + run.radius[j] - d
        t_in, t_out = crossings(overlap, dt)
        if t_in is None or t_out is None:
            raise RuntimeError(f"pair {p}: the disks did not touch and separate within the run")
        v_rel_after = float(vel[-1, j, 0] - vel[-1, i, 0])
        v_rel_before = float(vel[0, i, 0] - vel[0, j, 0])
        out.append((t_out - t_in, v_rel_after / v_rel_before))
    return out


def collision_point(kernel, integrator, tc_over_dt, work, *, e_n=None, gamma_n=None, law="paper"):
    work = Path(work)
    work.mkdir(parents=True, exist_ok=True)
    base = collision_config(integrator, tc_over_dt, e_n=e_n, gamma_n=gamma_n, law=law)
    base["output"]["snapshots"]["count"] = 0    # dt is not known yet
    try:
        v = tk.validate(kernel, base, work)
    except ValueError as err:
        return {"case": "collision", "integrator": integrator, "tc_over_dt": tc_over_dt, "law": law,
                "status": "refused", "message": str(err)}
    dt = float(v["derived"]["dt"])
    pair = v["derived"]["pairs"]["small-small"]
    gamma = float(v["derived"]["gamma_n"])
    t_ex, e_ex, _ = exact_collision(float(v["contact"]["k_n"]), gamma, SMALL_MASS / 2, law)
    cfg = collision_config(integrator, tc_over_dt, dt, e_n=e_n, gamma_n=gamma_n, law=law)
    r = tk.run(kernel, cfg, work, "collision")
    point = {"case": "collision", "integrator": integrator, "tc_over_dt": tc_over_dt, "law": law,
             "gamma_n": gamma, "e_n_formula": pair["e_n"], "dt": dt,
             "t_c_exact": t_ex, "e_n_exact": e_ex,
             "kernel_t_c_exact": pair["t_c_exact"], "kernel_e_n_exact": pair["e_n_exact"],
             "status": r.status(), "message": r.message if not r.ok else "", "cpu_s": r.cpu_s}
    if not r.ok:
        return point
    m = measure_collisions(read_run(r.out), dt)
    err_t = np.array([t / t_ex - 1 for t, _ in m])
    err_e = np.array([e / e_ex - 1 for _, e in m])
    point.update({
        "phases": len(m),
        "t_c_measured": [t for t, _ in m], "e_n_measured": [e for _, e in m],
        "t_c_error_max": float(np.max(np.abs(err_t))), "t_c_error_mean": float(np.mean(err_t)),
        "e_n_error_max": float(np.max(np.abs(err_e))), "e_n_error_mean": float(np.mean(err_e)),
    })
    r.out.unlink()
    return point


# ---- the elastic gas ---------------------------------------------------------------------

GAS = {"n": 100, "speed": 0.05, "R": 0.06, "seed": 3, "duration": 2.0, "sample": 1e-3}


def gas_config(integrator: str, tc_over_dt: float, *, skin=None, near_skin=None, n=GAS["n"], speed=GAS["speed"],
               R=GAS["R"], seed=GAS["seed"], duration=GAS["duration"], sample=GAS["sample"]) -> dict:
    """n small disks at `speed` in random directions between a smooth inner ring of 5 mm and a
    smooth outer ring at R + 6 mm; elastic (gamma_n = 0), frictionless (disks and rings)."""
    rng = np.random.default_rng(seed)
    disks = []
    while len(disks) < n:
        x, y = R * rng.uniform(-1, 1, 2)
        if not 0.012 < math.hypot(x, y) < R:
            continue
        if any(math.hypot(d[0] - x, d[1] - y) <= 2.2 * SMALL_RADIUS for d in disks):
            continue
        a = math.pi * rng.uniform(-1, 1)
        disks.append((x, y, speed * math.cos(a), speed * math.sin(a)))
    numerics = {"tc_over_dt": tc_over_dt, "integrator": integrator}
    if skin is not None:
        numerics["skin"] = skin
    if near_skin is not None:
        numerics["near_skin"] = near_skin
    return {
        "scene": "particles",
        "particles": [{"position": [x, y], "velocity": [vx, vy], "radius": SMALL_RADIUS} for x, y, vx, vy in disks],
        "contact": {"gamma_n": 0.0, "tangential_law": "none", "mu_wall": 0.0, "mu_disk": 0.0, "mu_bump": 0.0},
        "walls": {"enabled": True,
                  "inner": {"radius": 0.005, "omega": 0.0, "bump_radius": 0.0},
                  "outer": {"radius": R + 0.006, "omega": 0.0, "bump_radius": 0.0}},
        "numerics": numerics,
        "protocol": {"shear_time": duration},
        "output": {"snapshots": {"count": 0}, "observables_interval": sample, "progress_interval": 1e6},
    }


def energy_drift(run, t_c: float):
    """(drift, excursion, collisions): relative change of the energy between the first and the
    last contact-free samples; the largest |E/E0 - 1| over all samples (elastic energy
    included); collisions estimated as the time integral of n_contacts over t_c."""
    obs = run.observables
    t = obs["kinetic_energy_translational"][0]
    e = obs["kinetic_energy_translational"][1] + obs["kinetic_energy_rotational"][1] + obs["elastic_energy"][1]
    nc = obs["n_contacts"][1]
    free = np.flatnonzero(nc == 0)
    if free.size < 2:
        raise RuntimeError("no two contact-free samples: the gas is too dense for this measurement")
    e0 = e[free[0]]
    drift = float(e[free[-1]] / e0 - 1)
    excursion = float(np.max(np.abs(e[free[0]:] / e0 - 1)))
    collisions = float(np.sum(nc) * (t[1] - t[0]) / t_c)
    return drift, excursion, collisions, float(t[free[-1]] - t[free[0]])


def gas_point(kernel, integrator, tc_over_dt, work, *, skin=None, near_skin=None, seeds=(1, 2, 3, 4), **gas):
    """The gas at one setting, for each seed (initial positions and directions): the energy
    drift of each, their RMS, and the cost (kernel CPU s per simulated s, summed over seeds)."""
    work = Path(work)
    settings = {k: gas.get(k, v) for k, v in GAS.items() if k != "seed"}
    point = {"case": "gas", "integrator": integrator, "tc_over_dt": tc_over_dt,
             "skin": skin, "near_skin": near_skin, "seeds": list(seeds), **settings}
    cfgs = [gas_config(integrator, tc_over_dt, skin=skin, near_skin=near_skin, seed=s, **gas) for s in seeds]
    try:
        v = tk.validate(kernel, cfgs[0], work)
    except ValueError as err:
        return {**point, "status": "refused", "message": str(err)}
    t_c = float(v["derived"]["pairs"]["small-small"]["t_c"])
    point.update({"skin": v["numerics"]["skin"], "near_skin": v["numerics"]["near_skin"],
                  "dt": float(v["derived"]["dt"])})
    drifts, excursions, collisions, cpu = [], [], [], 0.0
    for s, cfg in zip(seeds, cfgs):
        r = tk.run(kernel, cfg, work, f"gas_seed{s}")
        cpu += r.cpu_s
        if not r.ok:
            return {**point, "status": r.status(), "message": f"seed {s}: {r.message}", "cpu_s": cpu}
        d, e, c, _ = energy_drift(read_run(r.out), t_c)
        drifts.append(d)
        excursions.append(e)
        collisions.append(c)
        r.out.unlink()
    point.update({
        "status": "ok", "message": "", "cpu_s": cpu,
        "cost": cpu / (len(seeds) * cfgs[0]["protocol"]["shear_time"]),
        "energy_drift": drifts, "energy_drift_rms": float(np.sqrt(np.mean(np.square(drifts)))),
        "energy_excursion_max": float(np.max(excursions)), "collisions": collisions,
    })
    return point


def collision_cases(kernel, integrator, tc_over_dt, work, cases, law="paper"):
    """Every case (label -> contact keys, null dropping a key) at one setting."""
    out = {}
    for label, keys in cases.items():
        keys = {k: v for k, v in keys.items() if v is not None}
        e_n, gamma_n = keys.pop("e_n", None), keys.pop("gamma_n", None)
        if keys:
            raise ValueError(f"collision case {label}: only e_n and gamma_n are varied, got {sorted(keys)}")
        out[label] = collision_point(kernel, integrator, tc_over_dt, Path(work) / label, e_n=e_n, gamma_n=gamma_n,
                                     law=law)
    return {"case": "collision", "integrator": integrator, "tc_over_dt": tc_over_dt, "cases": out}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case", choices=["collision", "gas"])
    ap.add_argument("--kernel", required=True)
    ap.add_argument("--integrator", required=True)
    ap.add_argument("--tc-over-dt", type=float, required=True)
    ap.add_argument("--cases", help="collision: JSON {label: {e_n or gamma_n}}")
    ap.add_argument("--e-n", type=float)
    ap.add_argument("--gamma-n", type=float)
    ap.add_argument("--law", default="paper")
    ap.add_argument("--skin", type=float)
    ap.add_argument("--near-skin", type=float)
    ap.add_argument("--n", type=int, default=GAS["n"])
    ap.add_argument("--speed", type=float, default=GAS["speed"])
    ap.add_argument("--radius", type=float, default=GAS["R"])
    ap.add_argument("--duration", type=float, default=GAS["duration"])
    ap.add_argument("--seeds", default="1,2,3,4")
    ap.add_argument("--work", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    if a.case == "collision" and a.cases:
        p = collision_cases(a.kernel, a.integrator, a.tc_over_dt, a.work, json.loads(a.cases), a.law)
    elif a.case == "collision":
        p = collision_point(a.kernel, a.integrator, a.tc_over_dt, a.work, e_n=a.e_n, gamma_n=a.gamma_n, law=a.law)
    else:
        p = gas_point(a.kernel, a.integrator, a.tc_over_dt, a.work, skin=a.skin, near_skin=a.near_skin,
                      seeds=[int(x) for x in a.seeds.split(",")], n=a.n, speed=a.speed, R=a.radius,
                      duration=a.duration)
    Path(a.out).write_text(json.dumps(p, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
