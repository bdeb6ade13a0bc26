"""Synthetic kernel output files that follow docs/data-format.md section 1.

The reduction tests build files with known answers from these helpers, and fake_kernel.py
uses them to stand in for the kernel when the workflow itself is under test. Element names,
partner kinds and the checksum come from shearcell_analysis.contract, as the kernel's do.
"""
import json
import sys
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from shearcell_analysis import contract  # noqa: E402

D_SMALL, D_LARGE = 7.42e-3, 8.99e-3


def base_config(r_in=0.1032, r_out=0.2524, omega_in=0.1, omega_out=0.0):
    return {
        "scene": "couette",
        "species": [{"name": "small", "diameter": D_SMALL, "weight": 0.0036, "count": 0},
                    {"name": "large", "diameter": D_LARGE, "weight": 0.005, "count": 0}],
        "walls": {"inner": {"radius": r_in, "omega": omega_in, "bump_radius": 0.001, "bump_spacing": 0.005, "bump_offset": 0.0},
                  "outer": {"radius": r_out, "omega": omega_out, "bump_radius": 0.001, "bump_spacing": 0.005, "bump_offset": 0.0}},
    }


def _series(group, name, step, time, value, unit):
    g = group.create_group(name)
    g["step"] = np.asarray(step, np.int64)
    g["time"] = np.asarray(time, np.float64)
    g["time"].attrs["unit"] = "s"
    g["value"] = value
    g["value"].attrs["unit"] = unit
    return g


def couette_phases(shear_start, shear_end):
    """(name, start, end) of the couette scene's phases: compression, a relaxation of 1 s, shear."""
    c1 = max(shear_start - 1.0, 0.0)
    return [("compression", 0.0, c1), ("relaxation", c1, shear_start), (contract.SHEAR, shear_start, shear_end)]


def write_phases(f, phases, measured=None):
    """/scene/phases as the kernel writes it: @names in order, @measured (when given), a group per
    phase with start, end, unit."""
    ph = f.create_group(contract.PHASES)
    ph.attrs[contract.PHASE_NAMES] = [name for name, _, _ in phases]
    if measured is not None:
        ph.attrs[contract.PHASE_MEASURED] = measured
    for name, start, end in phases:
        g = ph.create_group(name)
        g.attrs[contract.PHASE_START], g.attrs[contract.PHASE_END] = float(start), float(end)
        g.attrs["unit"] = "s"


def write_run(path, time, position, velocity, omega, radius, species, config,
              contacts=None, shear_start=5.0, scene=None, partner_kinds=contract.PARTNER_KINDS, phases=None):
    """Write a sealed run file. time [T] is after the start of shear; contacts is a list of T
    dicts with keys i, kind (index into partner_kinds), j, normal, fn, ft (or None for no
    /contacts group); phases: (name, start, end) of each phase in order (default: the couette
    scene's for shear_start > 0, else one phase shear from 0), ending at the last snapshot."""
    time = np.asarray(time, float)
    abs_time = time + shear_start
    step = np.round(abs_time / 4e-5).astype(np.int64)
    walls = config["walls"]
    with h5py.File(path, "w", userblock_size=contract.USERBLOCK) as f:
        f.create_group("h5md").attrs["version"] = np.array([1, 1])
        f.create_group("h5md/author").attrs["name"] = "synthetic"
        cr = f.create_group("h5md/creator")
        cr.attrs["name"] = "shearcell"
        cr.attrs["version"] = "synthetic"
        disks = f.create_group(contract.DISKS)
        box = disks.create_group("box")
        box.attrs["dimension"] = 2
        box.attrs["boundary"] = np.array([b"none", b"none"])
        box["edges"] = np.full(2, 2 * walls["outer"]["radius"])
        _series(disks, contract.POSITION, step, abs_time, np.asarray(position, float), "m")
        _series(disks, contract.VELOCITY, step, abs_time, np.asarray(velocity, float), "m s-1")
        _series(disks, contract.ANGULAR_VELOCITY, step, abs_time, np.asarray(omega, float), "s-1")
        disks[contract.RADIUS] = np.asarray(radius, float)
        disks[contract.RADIUS].attrs["unit"] = "m"
        disks[contract.SPECIES] = np.asarray(species, np.int32)
        disks[contract.MASS] = np.where(np.asarray(species) == 0, 3.67e-4, 5.10e-4)
        disks[contract.MASS].attrs["unit"] = "kg"
        obs = f.create_group(contract.OBSERVABLES)
        ot = np.arange(0, abs_time[-1] + 1e-9, 0.5)
        for name, unit in (("kinetic_energy_translational", "J"), ("torque_inner_ring", "N m"),
                           ("n_contacts", "1"), ("inner_ring_angle", "rad")):
            _series(obs, name, np.round(ot / 4e-5), ot, np.zeros_like(ot), unit)
        if contacts is not None:
            c = f.create_group(contract.CONTACTS)
            c.attrs[contract.PARTNER_KINDS_ATTR] = list(partner_kinds)
            c["step"], c["time"] = step, abs_time
            counts = [len(k["fn"]) for k in contacts]
            c["offset"] = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
            cat = lambda key, dt: np.concatenate([np.asarray(k[key], dt) for k in contacts]) if contacts else np.zeros(0, dt)
            c["i"], c["partner_kind"], c["j"] = cat("i", np.int32), cat("kind", np.int8), cat("j", np.int32)
            c["normal"] = cat("normal", np.float32).reshape(-1, 2)
            c["fn"], c["ft"] = cat("fn", np.float32), cat("ft", np.float32)
        for name in ("inner", "outer"):
            w = f.create_group(f"walls/{name}")
            nb = int(round(2 * np.pi * walls[name]["radius"] / walls[name]["bump_spacing"]))
            for k, v in (("radius", walls[name]["radius"]), ("omega", walls[name]["omega"]),
                         ("bump_radius", walls[name]["bump_radius"]), ("bump_count", nb),
                         ("bump_offset", walls[name]["bump_offset"])):
                w.attrs[k] = v
            w["bump_angle0"] = np.arange(nb) * 2 * np.pi / nb
        sc = f.create_group("scene")
        p0 = position[0] if scene is None else scene[0]
        p1 = position[0] if scene is None else scene[1]
        sc["initial_position"] = np.asarray(p0, float) * 1.2
        sc["compressed_position"] = np.asarray(p1, float)
        if phases is None:
            end = float(abs_time[-1]) if abs_time.size else shear_start
            phases = couette_phases(shear_start, end) if shear_start > 0 else [(contract.SHEAR, 0.0, end)]
        write_phases(f, phases)
        p = f.create_group(contract.PARAMETERS)
        p.attrs["config"] = json.dumps(config)
        p.attrs["derived"] = json.dumps({"t_c": {"0-0": 2.45e-3}, "e_n": {"0-0": 0.28}})
    contract.seal_result(path)


def ring_packing(r_in, r_out, d_small=D_SMALL, d_large=D_LARGE, large_every=7):
    """Non-overlapping disks on concentric rings filling the annulus: (xy [N,2], radius, species)."""
    xy, rad, spc = [], [], []
    r = r_in + d_large / 2
    k = 0
    while r + d_large / 2 <= r_out:
        m = int(np.floor(2 * np.pi * r / d_large))
        th = np.arange(m) * 2 * np.pi / m + 0.5 * (len(xy) % 2)
        xy.append(np.stack([r * np.cos(th), r * np.sin(th)], 1))
        s = ((np.arange(m) + k) % large_every == 0).astype(int)
        spc.append(s)
        rad.append(np.where(s == 1, d_large / 2, d_small / 2))
        r += d_large * np.sqrt(3) / 2
        k += 1
    return np.concatenate(xy), np.concatenate(rad), np.concatenate(spc)


def contacts_of(position, radius, r_in, r_out, rng, tol=0.6):
    """Disk pairs closer than (a_i + a_j) (1 + tol) and disks next to a ring, as contacts
    with exponential normal forces (mean 0.01 N)."""
    d = position[:, None, :] - position[None, :, :]
    dist = np.hypot(d[..., 0], d[..., 1])
    touch = np.triu(dist < (radius[:, None] + radius[None, :]) * (1 + tol), k=1)
    i, j = np.nonzero(touch)
    n = (position[j] - position[i]) / dist[i, j][:, None]
    kind = np.zeros(i.size, np.int8)
    rr = np.hypot(position[:, 0], position[:, 1])
    inner = np.flatnonzero(rr - radius < r_in + 0.5 * radius)
    er = position[inner] / rr[inner, None]
    i = np.concatenate([i, inner])
    j = np.concatenate([j, np.zeros(inner.size, int)])
    n = np.concatenate([n, -er])
    kind = np.concatenate([kind, np.full(inner.size, contract.PARTNER_KINDS.index("inner_wall"), np.int8)])
    fn = rng.exponential(0.01, i.size)
    ft = 0.2 * fn * rng.uniform(-1, 1, i.size)
    return {"i": i, "kind": kind, "j": j, "normal": n, "fn": fn, "ft": ft}


def sheared_run(path, config, times, contacts=False, seed=0, profile_length=2.0):
    """A run whose disks circle at v_t = V exp(-r / profile_length) (normalised r), spinning
    as if rolling, on the ring packing of config's cell: shaped like the paper's data."""
    rng = np.random.default_rng(seed)
    w = config["walls"]
    r_in, r_out = w["inner"]["radius"], w["outer"]["radius"]
    d_small = config["species"][0]["diameter"]
    xy0, radius, species = ring_packing(r_in, r_out, d_small, config["species"][-1]["diameter"])
    if w["inner"]["omega"] != 0:
        v_wall = w["inner"]["omega"] * r_in
        rn = (np.hypot(xy0[:, 0], xy0[:, 1]) - r_in) / d_small
        vt_n = np.exp(-rn / profile_length)
    else:
        v_wall = w["outer"]["omega"] * r_out
        rn = (np.hypot(xy0[:, 0], xy0[:, 1]) - r_in) / d_small
        vt_n = 1 - np.exp(-rn / profile_length * 2)
    rp = np.hypot(xy0[:, 0], xy0[:, 1])
    ang_speed = vt_n * v_wall / rp
    th0 = np.arctan2(xy0[:, 1], xy0[:, 0])
    T = len(times)
    pos = np.zeros((T, len(radius), 2))
    vel = np.zeros_like(pos)
    om = np.zeros((T, len(radius)))
    cts = []
    for k, t in enumerate(times):
        th = th0 + ang_speed * t
        pos[k] = np.stack([rp * np.cos(th), rp * np.sin(th)], 1)
        noise = 0.05 * v_wall * rng.standard_normal((len(radius), 2)) * vt_n[:, None]
        vel[k] = (ang_speed * rp)[:, None] * np.stack([-np.sin(th), np.cos(th)], 1) + noise
        om[k] = -vt_n * v_wall / radius * np.cos(rn) * 0.5
        if contacts:
            cts.append(contacts_of(pos[k], radius, r_in, r_out, rng))
    write_run(path, times, pos, vel, om, radius, species, config, contacts=cts if contacts else None)
    return path
