#!/usr/bin/python3
"""The same state raced against LAMMPS (docs/speed.md, "shearcell against LAMMPS").

1. Takes a prepared, sheared state of the reference cell (2911 disks): snapshot FRAME of
   --state RUN.h5, or, by default, a state this script prepares with the kernel
   (compression, 1 s of relaxation, 1 s of shear, Table II, mu_bottom 2e-5).
2. Exports it with `shearcell export` as a LAMMPS data file (disks, and the bumps of the
   rings as atoms), and the kernel's forces on that state.
3. Checks that LAMMPS (Debian's `lmp`: pair_style granular, hooke with absolute damping
   `damping velocity`, `tangential linear_nohistory` = Eq. 4, `limit_damping` = the
   kernel's normal law "clamp"; inner-ring bumps rotated by `fix move`, outer-ring bumps
   frozen, the smooth cylinders `fix wall/gran/region` with the same law; `fix nve/sphere
   disc`; `fix enforce2d`) computes the same forces on it. LAMMPS's pair style puts the
   tangential force at the middle of the overlap (torque (a - delta/2) f_t, the paper's
   a f_t): the torque check corrects for that arm, recomputing each contact here.
   The model of both sides: Eqs. 1, 2, 4 with normal law "clamp" and no bottom friction
   (LAMMPS has no Eq. 7); the kernel's bench case `lammps-model`.
4. Times the same number of steps of that state in both, one core each (taskset), in
   alternating rounds, and prints ns per disk-step of each and the ratio, with the spread.

Both sides count CPU time of their time loop only: the kernel's bench its thread CPU time,
LAMMPS its "Loop time" times its "% CPU use" (both exclude setup: reading, first neighbour
build). Both divide by the same number of disks (LAMMPS's atoms also hold the bumps).
Fairness: the same skin (0.1 d_small), LAMMPS checks its neighbour list every step and
rebuilds only when an atom moved half the skin (`every 1 delay 0 check yes`), its default
spatial sort stays on, no thermo or dump output in the timed run, bump-bump pairs excluded.

  /usr/bin/python3 bench/lammps_race.py [--state RUN.h5 [--frame N]] [--steps 20000]
                                         [--repeat 5] [--cpu 1] [--workdir DIR]
"""
import argparse
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
KERNEL = ROOT / "build" / "bin" / "shearcell"

# The kernel's model switched to what LAMMPS's granular pair style has.
MODEL_SET = ['contact.normal_law="clamp"', "bottom_friction.mu=0"]


def sh(cmd, cwd=None, cpu=None, timeout=3600):
    if cpu is not None:
        cmd = ["taskset", "-c", str(cpu), *cmd]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout, env=env)
    if r.returncode != 0:
        sys.exit(f"lammps_race: {' '.join(map(str, cmd))} failed ({r.returncode}):\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    return r


def prepare_state(work, cpu):
    """The bench's reference state as a run.h5 with one snapshot, contacts included."""
    cfg = {"bottom_friction": {"mu": 2e-5},
           "protocol": {"relax_time": 1.0, "shear_time": 1.1},
           "output": {"snapshots": {"start": 1.0, "interval": 0.05, "count": 1}, "contacts": True,
                      "progress_interval": 1e6}}
    (work / "state.json").write_text(json.dumps(cfg))
    sh([str(KERNEL), "run", "state.json", "-o", "state.h5", "--quiet"], cwd=work, cpu=cpu)
    return work / "state.h5"


def read_config(state):
    import h5py
    with h5py.File(state) as f:
        c = f["parameters"].attrs["config"]
        return json.loads(c.decode() if isinstance(c, bytes) else c)


# The LAMMPS setups timed: (pair style, smooth cylinders modelled).
VARIANTS = {
    # The kernel's model, less the smooth cylinders, which the bumps keep the disks from
    # (the force check says whether any disk of the state touches one): the headline.
    "granular": ("granular", False),
    # The same with the smooth cylinders as granular walls: the whole model.
    "granular+walls": ("granular", True),
    # LAMMPS's leanest granular pair style (timing only: damping gamma m_eff, here with m_eff
    # of two small disks, so forces are close to the kernel's, not the same).
    "gran/hooke": ("gran/hooke", False),
}


def lammps_input(cfg, data, steps, dump=None, style="granular", walls=True):
    """The LAMMPS script for one variant (VARIANTS)."""
    law = cfg["contact"]
    ring_in = cfg["walls"]["inner"]
    if cfg["walls"]["outer"]["omega"] != 0:
        sys.exit("lammps_race: only states with the outer ring at rest are modelled")
    ns = len(cfg["species"])
    t_in, t_out = ns + 1, ns + 2
    lines = [
        "units si", "dimension 2", "atom_style sphere", "boundary f f p", "comm_modify vel yes",
        f"read_data {data}",
        f"group disks type <> 1 {ns}", f"group inner type {t_in}", f"group outer type {t_out}",
    ]
    if style == "granular":
        lines += ["pair_style granular",
        # hooke k_n damp (damping velocity: the damping force is -damp v_n, absolute, Eq. 1-2);
        # linear_nohistory x_gamma_t mu: f_t = -min(x_gamma_t damp |v_t|, mu |F_n|), Eq. 4;
        # limit_damping: F_n >= 0, the kernel's "clamp".
        f"pair_coeff * * hooke {law['k_n']!r} {law['gamma_n']!r} tangential linear_nohistory "
        f"{law['gamma_t'] / law['gamma_n']!r} {law['mu_disk']!r} damping velocity limit_damping",
        f"pair_coeff 1*{ns} {t_in}*{t_out} hooke {law['k_n']!r} {law['gamma_n']!r} tangential linear_nohistory "
        f"{law['gamma_t'] / law['gamma_n']!r} {law['mu_bump']!r} damping velocity limit_damping"]
        wall = (f"granular hooke {law['k_n']!r} {law['gamma_n']!r} tangential linear_nohistory "
                f"{law['gamma_t'] / law['gamma_n']!r} {law['mu_wall']!r} damping velocity limit_damping")
    elif style == "gran/hooke":
        sp = cfg["species"][0]
        meff = sp["weight"] / cfg["gravity"] / 2
        hooke = f"{law['k_n']!r} 0 {law['gamma_n'] / meff!r} {law['gamma_t'] / meff!r} {law['mu_disk']!r} 1"
        lines += [f"pair_style gran/hooke {hooke}", "pair_coeff * *"]
        wall = f"hooke {hooke}"
    else:
        raise ValueError(style)
    lines += [
        f"neighbor {cfg['numerics']['skin']!r} bin",
        f"neigh_modify every 1 delay 0 check yes exclude type {t_in} {t_in} exclude type {t_in} {t_out} "
        f"exclude type {t_out} {t_out}",
        f"timestep {cfg['numerics']['dt']!r}",
    ]
    if walls:
        # The smooth cylinders of the rings: the outer one (at rest, disks inside) as a
        # granular zcylinder wall; the inner one (disks outside, turning) as a granular wall
        # on a rotating cylinder region. A region's surface speed is its angle's change over
        # the last step, so the clock starts at step 1 with the angle omega * step * dt (at
        # step 0 LAMMPS takes the region as at rest).
        lines += ["reset_timestep 1",
                  f"variable theta equal {ring_in['omega']!r}*step*dt",
                  f"region ring_in cylinder z 0 0 {ring_in['radius']!r} -1 1 side out rotate v_theta 0 0 0 0 0 1",
                  f"fix wall_in disks wall/gran/region {wall} region ring_in",
                  f"fix wall_out disks wall/gran {wall} zcylinder {cfg['walls']['outer']['radius']!r}"]
    lines += ["fix integrate disks nve/sphere disc"]
    if ring_in["omega"] != 0:
        period = 2 * math.pi / ring_in["omega"]
        lines.append(f"fix turn inner move rotate 0 0 0 0 0 1 {period!r}")
    lines += ["fix flat all enforce2d", f"thermo {max(steps, 1)}", f"run {steps}"]
    if dump:
        lines.append(f"write_dump all custom {dump} id type x y fx fy tqz modify format float %.17g sort id")
    return "\n".join(lines) + "\n"


def lammps_torque_arm_correction(data, cfg, n_disks):
    """LAMMPS's granular pair style puts the tangential force at the middle of the overlap:
    torque (a_i - delta/2) f_t, where the kernel (the paper) takes a_i f_t. Returns, per disk,
    sum over its contacts of -(delta/2) f_t, from the same contact law evaluated here."""
    from scipy.spatial import cKDTree
    atoms, vel, sec = {}, {}, None
    for line in open(data):
        s = line.split()
        if not s:
            continue
        if s[0] in ("Atoms", "Velocities"):
            sec = s[0]
            continue
        if sec == "Atoms" and len(s) >= 7:
            atoms[int(s[0])] = (int(s[1]), float(s[2]) / 2, float(s[4]), float(s[5]))
        elif sec == "Velocities" and len(s) >= 7:
            vel[int(s[0])] = (float(s[1]), float(s[2]), float(s[6]))
    ids = sorted(atoms)
    typ = np.array([atoms[i][0] for i in ids])
    a = np.array([atoms[i][1] for i in ids])
    x = np.array([[atoms[i][2], atoms[i][3]] for i in ids])
    v = np.array([vel[i][:2] for i in ids])
    w = np.array([vel[i][2] for i in ids])
    ns = len(cfg["species"])
    law = cfg["contact"]
    pairs = np.array(sorted(cKDTree(x).query_pairs(2 * a.max())))
    i, j = pairs[:, 0], pairs[:, 1]
    keep = (i < n_disks) | (j < n_disks)
    i, j = i[keep], j[keep]
    d = x[j] - x[i]
    dist = np.hypot(d[:, 0], d[:, 1])
    delta = a[i] + a[j] - dist
    touch = delta > 0
    i, j, d, dist, delta = i[touch], j[touch], d[touch], dist[touch], delta[touch]
    n = d / dist[:, None]
    u = v[i] - v[j]
    vn = (u * n).sum(1)
    vt = -u[:, 0] * n[:, 1] + u[:, 1] * n[:, 0] + w[i] * a[i] + w[j] * a[j]
    fn = np.maximum(law["k_n"] * delta + law["gamma_n"] * vn, 0.0)
    mu = np.where((typ[i] > ns) | (typ[j] > ns), law["mu_bump"], law["mu_disk"])
    ft = -np.clip(law["gamma_t"] * vt, -mu * fn, mu * fn)
    corr = np.zeros(len(ids))
    np.add.at(corr, i, -0.5 * delta * ft)
    np.add.at(corr, j, -0.5 * delta * ft)
    return corr[:n_disks], len(i)


def compare(work, cfg, n, K, walls):
    name = "walls" if walls else "nowalls"
    (work / f"check_{name}.in").write_text(lammps_input(cfg, "state.data", 0, dump=f"lammps_forces_{name}.dump",
                                                         walls=walls))
    sh(["lmp", "-in", f"check_{name}.in", "-log", "none", "-screen", f"check_{name}.screen"], cwd=work)
    L = np.loadtxt(work / f"lammps_forces_{name}.dump", skiprows=9)
    L = L[L[:, 0] <= n]
    assert np.array_equal(K[:, 0], L[:, 0]), "atom ids differ"
    corr, ncontacts = lammps_torque_arm_correction(work / "state.data", cfg, n)
    F = np.hypot(K[:, 1], K[:, 2])
    f_rms, t_rms = math.sqrt((F ** 2).mean()), math.sqrt((K[:, 3] ** 2).mean())
    dfx, dfy = np.abs(L[:, 4] - K[:, 1]).max(), np.abs(L[:, 5] - K[:, 2]).max()
    dt_raw = np.abs(L[:, 6] - K[:, 3]).max()
    dt_arm = np.abs(L[:, 6] - (K[:, 3] + corr)).max()
    res = {"disks": n, "contacts": int(ncontacts), "force_rms_N": f_rms, "max_dfx_N": dfx, "max_dfy_N": dfy,
           "max_dforce_rel": max(dfx, dfy) / f_rms, "max_dtorque_rel_raw": dt_raw / t_rms,
           "max_dtorque_rel_with_arm": dt_arm / t_rms}
    res["same"] = bool(res["max_dforce_rel"] < 1e-9 and res["max_dtorque_rel_with_arm"] < 1e-9)
    return res


def check_forces(work, state, frame, cfg):
    """The kernel's and LAMMPS's forces on the state: LAMMPS with the smooth cylinders as
    walls (the whole model) and without (the bumps alone): the latter is only the same model
    if no disk of the state touches a cylinder. Returns (same with walls, results)."""
    sh([str(KERNEL), "export", str(state), "--frame", str(frame), "--lammps", "state.data", "--forces",
        "kernel_forces.txt", *sum((["--set", s] for s in MODEL_SET), [])], cwd=work)
    K = np.loadtxt(work / "kernel_forces.txt")
    n = len(K)
    out = {}
    for walls in (True, False):
        res = compare(work, cfg, n, K, walls)
        out["walls" if walls else "no_walls"] = res
        print(f"forces on the state, LAMMPS {'with' if walls else 'without'} the smooth cylinders: {n} disks, "
              f"{res['contacts']} contacts; force rms {res['force_rms_N']:.4g} N")
        print(f"  |F_lammps - F_shearcell| max {max(res['max_dfx_N'], res['max_dfy_N']):.3g} N = "
              f"{res['max_dforce_rel']:.2g} of the rms force")
        print(f"  torques: max difference {res['max_dtorque_rel_raw']:.2g} of the rms torque as they come (LAMMPS's "
              f"arm a - delta/2, the kernel's a); {res['max_dtorque_rel_with_arm']:.2g} after the arm correction")
        print("  same forces:", "yes" if res["same"] else "NO")
    out["disks"] = n
    out["contacts"] = out["walls"]["contacts"]
    return out["walls"]["same"], out


LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
CPU_USE = re.compile(r"([0-9.]+)% CPU use with (\d+) MPI tasks x (\d+) OpenMP threads")


def time_lammps(work, cfg, steps, n_disks, cpu, variant="granular"):
    style, walls = VARIANTS[variant]
    name = "race_" + variant.replace("/", "_").replace("+", "_") + ".in"
    (work / name).write_text(lammps_input(cfg, "state.data", steps, style=style, walls=walls))
    r = sh(["lmp", "-in", name, "-log", "none"], cwd=work, cpu=cpu)
    (work / (name[:-3] + ".out")).write_text(r.stdout)  # the last round's output, with LAMMPS's timing breakdown
    m, c = LOOP.search(r.stdout), CPU_USE.search(r.stdout)
    if not m or not c:
        sys.exit("lammps_race: no loop time in LAMMPS's output:\n" + r.stdout[-2000:])
    wall, cpu_share = float(m.group(1)), float(c.group(1)) / 100
    builds = re.search(r"Neighbor list builds = (\d+)", r.stdout)
    return {"ns_cpu": wall * cpu_share * 1e9 / (steps * n_disks), "ns_wall": wall * 1e9 / (steps * n_disks),
            "atoms": int(m.group(4)), "builds": int(builds.group(1)) if builds else None}


def time_shearcell(work, state, frame, steps, cpu):
    r = sh([str(KERNEL), "bench", "--state", str(state), "--frame", str(frame), "--case", "lammps-model",
            "--steps", str(steps)], cwd=work, cpu=cpu)
    ns = float(re.search(r"ns_per_particle_step ([0-9.eE+-]+)", r.stdout).group(1))
    m = re.search(r"round 1: ([0-9.]+) s cpu, ([0-9.]+) s wall", r.stderr)
    disks = int(re.search(r"disks (\d+)", r.stdout).group(1))
    rebuilds = int(re.search(r"table_rebuilds (\d+)", r.stdout).group(1))
    return {"ns_cpu": ns, "ns_wall": ns * float(m.group(2)) / float(m.group(1)), "disks": disks, "builds": rebuilds}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--state", help="run.h5 holding the state (default: prepare one)")
    p.add_argument("--frame", type=int, default=-1)
    p.add_argument("--steps", type=int, default=20000)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--cpu", type=int, default=1, help="the core both sides are pinned to")
    p.add_argument("--workdir", help="keep the files here (default: a temporary directory)")
    p.add_argument("--json", help="write the results here")
    p.add_argument("--variants", default="granular,granular+walls,gran/hooke",
                   help="LAMMPS setups to time (VARIANTS in this file)")
    a = p.parse_args()
    if not KERNEL.exists():
        sys.exit(f"lammps_race: {KERNEL} is not built (./install.sh)")
    if not shutil.which("lmp"):
        sys.exit("lammps_race: LAMMPS is not installed (apt-get install lammps)")
    work = Path(a.workdir) if a.workdir else Path(tempfile.mkdtemp(prefix="lammps_race_"))
    work.mkdir(parents=True, exist_ok=True)
    cpu_model = next((l.split(":", 1)[1].strip() for l in subprocess.run(["lscpu"], capture_output=True, text=True)
                      .stdout.splitlines() if l.startswith("Model name")), "?")
    load_before = os.getloadavg()[0]
    print(f"CPU: {cpu_model}; load before: {load_before:.2f}; pinned to core {a.cpu}")
    state = Path(a.state).resolve() if a.state else prepare_state(work, a.cpu)
    cfg = read_config(state)
    for s in MODEL_SET:
        k, v = s.split("=", 1)
        sec, key = k.split(".")
        cfg[sec][key] = json.loads(v)
    ok, check = check_forces(work, state, a.frame, cfg)
    if not ok:
        sys.exit("lammps_race: LAMMPS and shearcell disagree on the forces; not timing")
    variants = [v for v in a.variants.split(",") if v]
    for v in variants:
        if v not in VARIANTS:
            sys.exit(f"lammps_race: no LAMMPS variant {v!r} ({', '.join(VARIANTS)})")
    if not check["no_walls"]["same"] and "granular" in variants:
        print("note: a disk of the state touches a smooth cylinder, so 'granular' (no walls) is not the same model "
              "here; read 'granular+walls'")
    sides = ["shearcell"] + variants
    rounds = []
    for r in range(a.repeat):
        order = sides if r % 2 == 0 else sides[::-1]
        res = {}
        for side in order:
            res[side] = (time_shearcell(work, state, a.frame, a.steps, a.cpu) if side == "shearcell"
                         else time_lammps(work, cfg, a.steps, check["disks"], a.cpu, side))
        sc = res["shearcell"]["ns_cpu"]
        print(f"round {r + 1}: shearcell {sc:.2f} ns per disk-step (cpu; {res['shearcell']['builds']} rebuilds)"
              + "".join(f"; LAMMPS {v} {res[v]['ns_cpu']:.2f} ns, ratio {res[v]['ns_cpu'] / sc:.2f} "
                        f"({res[v]['builds']} builds)" for v in variants), flush=True)
        rounds.append(res)
    sc = [r["shearcell"]["ns_cpu"] for r in rounds]
    summary = {"cpu": cpu_model, "steps": a.steps, "repeat": a.repeat, "disks": check["disks"],
               "shearcell_ns_min": min(sc), "shearcell_ns": sc, "check": check, "variants": {},
               "load_before": load_before, "load_after": os.getloadavg()[0]}
    print(f"{a.steps} steps of {check['disks']} disks, {a.repeat} rounds, pinned to core {a.cpu}; load "
          f"{load_before:.2f} before, {summary['load_after']:.2f} after; shearcell {min(sc):.2f} ns per disk-step (min)")
    for v in variants:
        lam = [r[v]["ns_cpu"] for r in rounds]
        ratios = [r[v]["ns_cpu"] / r["shearcell"]["ns_cpu"] for r in rounds]
        summary["variants"][v] = {"ns": lam, "ns_min": min(lam), "ratio_of_minima": min(lam) / min(sc),
                                  "ratios": ratios, "ratio_median": statistics.median(ratios),
                                  "same_forces": check["walls" if VARIANTS[v][1] else "no_walls"]["same"]
                                  if VARIANTS[v][0] == "granular" else False}
        print(f"  LAMMPS {v:15s} {min(lam):7.2f} ns (min): ratio of minima {min(lam) / min(sc):.2f}, per round "
              f"{min(ratios):.2f}-{max(ratios):.2f} (median {statistics.median(ratios):.2f})"
              + ("" if summary["variants"][v]["same_forces"] else "  [not the same forces: timing only]"))
    if a.json:
        Path(a.json).write_text(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
