"""Synthetic results/ trees laid out as docs/data-format.md promises, for the paper_checks tests.

`paper_world` builds a cell that behaves as the paper says (exponential shear zone, oscillating
spin, layered phi, …), so the checks should mostly pass on it; keyword switches break single
features so a test can watch the matching claim fail. No number here is meant as a prediction:
the derived contact values (Table II's t_c, e_n and the head-on collision's) are computed from
the paper's contact law by `head_on`, not typed in. Files are written through
shearcell_analysis.contract, as the workflow writes them.
"""
from __future__ import annotations

import json
from pathlib import Path

import h5py
import numpy as np
import xarray as xr

from shearcell_analysis import contract

D_SMALL, R_IN, R_OUT = 7.42e-3, 0.1032, 0.2524
GAP = (R_OUT - R_IN) / D_SMALL
# Table II
K_N, GAMMA_N, G = 352.1, 0.19, 9.81
WEIGHT = {"small": 0.0036, "large": 0.005}


def config(omega_in=0.1, omega_out=0.0, mu_bottom=2e-5):
    return {
        "scene": "couette", "gravity": 9.81,
        "species": [{"name": "small", "diameter": D_SMALL, "weight": 0.0036, "count": 2511},
                    {"name": "large", "diameter": 8.99e-3, "weight": 0.005, "count": 400}],
        "walls": {"inner": {"radius": R_IN, "omega": omega_in},
                  "outer": {"radius": R_OUT, "omega": omega_out}},
        "numerics": {"tc_over_dt": 60, "integrator": "verlet"},
        "bottom_friction": {"mu": mu_bottom, "v_reg": 1e-5},
    }


def head_on(k, gamma, m_eff):
    """A head-on collision under the paper's normal law, f = k delta + gamma delta' (Eqs. 1-2),
    with the dissipative part dropped once the total would attract (normal_law "paper"):
    (t_c, e_n) of the small-eta formulas t_c = pi / omega, e_n = exp(-eta t_c), and the
    collision's exact (t_c_exact, e_n_exact), in closed form. Independent of the kernel.

    Until the switch, delta = (v0/w) e^(-eta t) sin(w t) (w^2 = k/m - eta^2, eta = gamma/2m);
    the total force vanishes at tan(w t_s) = -gamma w / (k - gamma eta); from there the contact
    is a lossless spring, which releases the disk with speed sqrt(v^2 + (k/m) delta^2) at
    delta = 0.
    """
    w0, eta = np.sqrt(k / m_eff), gamma / (2 * m_eff)
    w = np.sqrt(w0 ** 2 - eta ** 2)
    t_c = np.pi / w
    ts = (np.pi - np.arctan2(gamma * w, k - gamma * eta)) / w
    d = np.exp(-eta * ts) * np.sin(w * ts) / w
    v = np.exp(-eta * ts) * (np.cos(w * ts) - eta / w * np.sin(w * ts))
    return {"t_c": float(t_c), "e_n": float(np.exp(-eta * t_c)),
            "t_c_exact": float(ts + np.arctan(-d * w0 / v) / w0), "e_n_exact": float(np.hypot(v, w0 * d))}


def derived(k=K_N, gamma=GAMMA_N, tc_over_dt=60):
    """/parameters@derived as the kernel writes it (kernel/src/io/config.cpp), pairs named after
    the species, with m = G/g (mass_model weight); a wall has infinite mass."""
    m = {s: w / G for s, w in WEIGHT.items()}
    pairs = {"small-small": m["small"] / 2, "small-large": m["small"] * m["large"] / (m["small"] + m["large"]),
             "small-wall": m["small"]}
    out = {name: {**head_on(k, gamma, me), "m_eff": me} for name, me in pairs.items()}
    return {"pairs": out, "dt": out["small-small"]["t_c"] / tc_over_dt, "tc_over_dt": tc_over_dt}


DERIVED = derived()


def _attrs(da, units, long_name, cell_methods=None):
    da.attrs.update(units=units, long_name=long_name)
    if cell_methods:
        da.attrs["cell_methods"] = cell_methods
    return da


def _laplace_pdf(bins, centre, width):
    p = np.exp(-np.abs(bins - centre) / width)
    return p / (p.sum() * (bins[1] - bins[0]))


def _circular_bumps(angle, peaks):
    y = np.full_like(angle, 0.2)
    for centre, height in peaks:
        d = ((angle - centre) + 90.0) % 180.0 - 90.0
        y += height * np.exp(-0.5 * (d / 7.0) ** 2)
    return y / (y.sum() * (angle[1] - angle[0]))


# disks of one seed in each fabric ring of the paper's cell (r in [0, 6.6], [6.6, 13.2], [13.2, 20])
FABRIC_COUNT = (690, 950, 1200)


def fabric_angles():
    """Bin centres of the reduction's fabric histogram: 36 bins of 5 degrees over (-90, 90]."""
    return np.arange(-87.5, 90.0, 5.0)


def triangle_hist(into=0.3, sense=1.0):
    """Density of a shear-zone-like fabric: peaks at 90 and +-30 degrees, the one `sense` x 30
    raised by `into`."""
    return _circular_bumps(fabric_angles(), [(90, 1.0), (30 * sense, 1.0 + into), (-30 * sense, 1.0)])


def reduced_run(amplitude=0.5, decay=1.0, floor=1e-5, spin_amp=0.3, layered=True,
                fabric_into=0.3, omega_in=0.1, omega_out=0.0, corotating=False,
                tail=0.85, drift=0.0, seed=0, run_id="synthetic", derived_values=None,
                block_revolutions=1.0, fabric=None):
    """block_revolutions: the length of each of the 10 vt_block blocks in revolutions of the
    driving ring, the first starting after the first revolution (1: a run of 11 revolutions;
    0.1: a 2-revolution run's second revolution cut in ten). fabric: the [3, 36] histogram
    densities (default: a triangle in the shear zone and at the outer ring, nearly even between)."""
    rng = np.random.default_rng(seed)
    r = np.linspace(0.2, GAP - 0.3, 50)
    if corotating:
        vt = (R_IN + r * D_SMALL) / R_OUT * (1 - 0.5 * np.exp(-r / 0.8))
    else:
        vt = amplitude * np.exp(-r / decay) + floor
    err = 0.01 * np.abs(vt) + 2e-7
    rms = 0.3 * np.exp(-r / 1.2) + 0.002 * np.exp(-r / 40)
    spin = spin_amp * np.exp(-r / 1.5) * np.cos(np.pi * r)
    n_block = 10
    block = vt[None, :] + rng.normal(0, 1, (n_block, r.size)) * err * np.sqrt(n_block)
    block += drift * np.arange(n_block)[:, None] * vt[None, :]

    r_phi = np.arange(0.025, GAP, 0.05)
    phi = 0.80 - 0.02 * np.exp(-r_phi / 3)
    if layered:
        phi += 0.05 * np.cos(2 * np.pi * r_phi / 0.95) * np.exp(-r_phi / 3)
        phi += 0.05 * np.cos(2 * np.pi * (GAP - r_phi) / 0.95) * np.exp(-(GAP - r_phi) / 3)

    bins = np.linspace(-1, 1, 401)
    r_pdf = np.array([1.0, 4.0, 10.0])
    widths = {"vt": [0.15, 0.05, 0.02], "vr": [0.1, 0.04, 0.015], "spin": [0.3, 0.1, 0.04]}
    centres = {"vt": np.interp(r_pdf, r, vt), "vr": np.zeros(3), "spin": np.zeros(3)}

    angle = fabric_angles()
    sense = 1.0 if omega_in >= 0 else -1.0
    hist = np.stack([
        triangle_hist(fabric_into, sense),
        _circular_bumps(angle, [(90, 0.05), (30, 0.05), (-30, 0.05)]),
        _circular_bumps(angle, [(90, 1.0), (30, 1.0), (-30, 1.0)]),
    ]) if fabric is None else np.asarray(fabric, float)
    period = 2 * np.pi / abs(omega_in if omega_in != 0 else omega_out)
    block_start = period * (1.0 + block_revolutions * np.arange(n_block))

    f_bin = np.logspace(-2, np.log10(20), 40)
    force = tail * np.exp(-tail * f_bin)

    # a 10-disk straight chain of strong contacts in a lattice of weak ones
    xs = np.arange(12) * D_SMALL
    seg = [(x0, 0.0, x0 + D_SMALL, 0.0, 3.0) for x0 in xs[:10]]
    seg += [(x0, D_SMALL, x0, 2 * D_SMALL, 0.3) for x0 in xs]
    seg = np.array(seg)

    ds = xr.Dataset(coords={"r": ("r", r), "r_phi": ("r_phi", r_phi), "r_pdf": ("r_pdf", r_pdf),
                            "bin_vt": ("bin_vt", bins), "bin_vr": ("bin_vr", bins),
                            "bin_spin": ("bin_spin", bins), "angle": ("angle", angle),
                            "ring": ("ring", [0, 1, 2]), "f_bin": ("f_bin", f_bin),
                            "block": ("block", np.arange(n_block))})
    mean = "time: mean r: mean"
    ds["vt_mean"] = _attrs(xr.DataArray(vt, dims="r"), "1", "mean tangential velocity", mean)
    ds["vr_mean"] = _attrs(xr.DataArray(np.zeros_like(r), dims="r"), "1", "mean radial velocity", mean)
    ds["spin_mean"] = _attrs(xr.DataArray(spin, dims="r"), "1", "mean normalised spin", mean)
    ds["vt_rms"] = _attrs(xr.DataArray(rms, dims="r"), "1", "rms of v_t")
    ds["vr_rms"] = _attrs(xr.DataArray(0.7 * rms, dims="r"), "1", "rms of v_r")
    ds["spin_rms"] = _attrs(xr.DataArray(1.5 * rms, dims="r"), "1", "rms of s")
    ds["vt_mean_err"] = _attrs(xr.DataArray(err, dims="r"), "1", "standard error of vt_mean")
    ds["vt_mean_far"] = _attrs(xr.DataArray(vt, dims="r"), "1", "mean tangential velocity, far-field window", mean)
    ds["vt_mean_far_err"] = _attrs(xr.DataArray(err, dims="r"), "1", "standard error of vt_mean_far")
    ds["vt_block"] = _attrs(xr.DataArray(block, dims=("block", "r")), "1", "vt_mean per block", mean)
    ds["block_start"] = _attrs(xr.DataArray(block_start, dims="block"), "s", "first snapshot of the block")
    ds["block_end"] = _attrs(xr.DataArray(block_start + block_revolutions * period - 0.2, dims="block"), "s",
                             "last snapshot of the block")
    ds["phi"] = _attrs(xr.DataArray(phi, dims="r_phi"), "1", "area fraction")
    for v in ("vt", "vr", "spin"):
        p = np.stack([_laplace_pdf(bins, c, w) for c, w in zip(centres[v], widths[v])])
        ds[f"pdf_{v}"] = _attrs(xr.DataArray(p, dims=("r_pdf", f"bin_{v}")), "1", f"pdf of {v}")
    ds["fabric_angle_hist"] = _attrs(xr.DataArray(hist, dims=("ring", "angle")), "deg-1", "fabric orientation")
    ds["ring_bounds"] = _attrs(xr.DataArray([[0, 6.6], [6.6, 13.2], [13.2, 20.0]], dims=("ring", "nv")), "1", "ring limits in r")
    ds["fabric_count"] = _attrs(xr.DataArray(np.asarray(FABRIC_COUNT, np.int64), dims="ring"), "1", "disks in each ring")
    ds["force_pdf"] = _attrs(xr.DataArray(force, dims="f_bin"), "1", "p(f/<f>)")
    ds["force_pdf"].attrs.update(tail_exponent=-tail, tail_exponent_err=0.02)
    for i, name in enumerate(["chain_x0", "chain_y0", "chain_x1", "chain_y1"]):
        ds[name] = _attrs(xr.DataArray(seg[:, i], dims="chain"), "m", name)
    ds["chain_fn"] = _attrs(xr.DataArray(seg[:, 4], dims="chain"), "N", "normal force")
    ds.attrs.update(source="synthetic", run_id=run_id,
                    config=json.dumps(config(omega_in, omega_out)),
                    derived=json.dumps(DERIVED if derived_values is None else derived_values),
                    spin_sign_convention="s = -omega_z d_small / (2 omega_in R_in)")
    return ds


def _study(runs, dim, values):
    # the phi study's dim is named like the phi(r_phi) variable: there the profile is phi_r
    # (docs/data-format.md §3)
    runs = [ds.rename({dim: f"{dim}_r"}) if dim in ds.data_vars else ds for ds in runs]
    ds = xr.concat(runs, dim=xr.DataArray(values, dims=dim, name=dim), combine_attrs="drop_conflicts")
    ds[dim].attrs.update(units="1", long_name=dim)
    ds.attrs[contract.PARAMETER_DIM_ATTR] = dim
    return ds


def paper_world(root, spin_amp=0.3, layered=True, drift=0.0, missing=(), stop_run=True, tail=0.85,
                derived_values=None):
    """Write results/{studies,reduced}/ and the bottom-friction run under `root`.
    tail: decay rate of p(f/<f>) (stored as tail_exponent = -tail); derived_values: the
    reference run's /parameters@derived (default: `derived()` of Table II)."""
    root = Path(root)
    (root / "studies").mkdir(parents=True, exist_ok=True)
    (root / "reduced").mkdir(parents=True, exist_ok=True)
    ref = reduced_run(spin_amp=spin_amp, layered=layered, drift=drift, run_id="ref", tail=tail,
                      derived_values=derived_values)
    studies = {
        "reference": ref,
        "base": reduced_run(decay=1.2, drift=drift, run_id="base", seed=1, block_revolutions=0.1),
        "outer": reduced_run(corotating=True, omega_in=0.0, omega_out=0.1, run_id="outer"),
        "reversed": reduced_run(omega_in=-0.1, run_id="reversed"),
        "mu": _study([reduced_run(a, d) for a, d in [(0.5, 1.06), (0.6, 1.0268), (0.65, 1.01), (0.7, 1.0)]],
                     "mu", [0.05, 0.2, 0.44, 1.0]),
        "e_n": _study([reduced_run(a) for a in (0.50, 0.49, 0.52, 0.50)], "e_n", [0.2, 0.3, 0.6, 0.8]),
        "alpha": _study([reduced_run(a) for a in (0.5, 0.50, 0.502, 0.498)], "alpha", [0.0, 0.1, 0.5, 1.0]),
        "mu_bottom": _study([reduced_run(0.5, d) for d in (1.2, 1.0, 0.8, 0.7, 0.5)], "mu_bottom",
                            [0.0, 1e-6, 1e-5, 2e-5, 1e-4]),
        "phi": _study([reduced_run(a, d) for a, d in [(0.005, 1), (0.3, 1), (0.5, 1), (0.55, 1), (0.02, 0.5)]],
                      "phi", [0.784, 0.793, 0.811, 0.824, 0.834]),
    }
    contract.write_dataset(ref, root / "reduced" / "ref.nc", "tests/synthetic_results.py paper_world")
    for name, ds in studies.items():
        if name not in missing:
            ds.attrs["study"] = name
            ds.attrs.setdefault(contract.PARAMETER_DIM_ATTR, "")
            contract.write_dataset(ds, root / "studies" / f"{name}.nc", "tests/synthetic_results.py paper_world")
    if stop_run:
        write_stop_run(root / "checks" / "bottom_stop" / "run.h5")
    return root


def write_stop_run(path, v0=0.01, mu=2e-5, g=9.81, interval=0.5, duration=60.0):
    """An H5MD-shaped one-disk file whose disk decelerates at mu g, as Eq. 7 says; sealed with
    the contract's checksum like a kernel result."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    t = np.arange(0.0, duration + 1e-9, interval)
    speed = np.maximum(v0 - mu * g * t, 0.0)
    vel = np.zeros((t.size, 1, 2))
    vel[:, 0, 0] = speed
    cfg = {"scene": "particles", "gravity": g, "bottom_friction": {"mu": mu, "v_reg": 1e-5}}
    with h5py.File(path, "w", userblock_size=contract.USERBLOCK) as f:
        grp = f.create_group(f"{contract.DISKS}/{contract.VELOCITY}")
        grp["step"] = np.arange(t.size, dtype=np.int64)
        grp["time"] = t
        grp["value"] = vel
        f.create_group(contract.PARAMETERS).attrs["config"] = json.dumps(cfg)
    contract.seal_result(path)
    return path
