"""Reduce one kernel run to the Dataset of docs/data-format.md section 2."""
import json

import numpy as np
import xarray as xr

from . import contract, fabric, forces, packing, packing_state, profiles, stress
from .contract import read_run
from .kinematics import SPIN_SIGN_CONVENTION, ReductionError, normalised, polar, select
from .provenance import git_revision

# The paper's averaging: the defaults of workflow/schemas/config.schema.yaml `reduce`.
PAPER_SETTINGS = {
    "kinematics": {"start": 62.8, "end": 122.8, "spacing": 0.2},
    "fabric": {"start": 62.8, "end": None, "spacing": 0.2},
    "forces": {"start": 62.8, "end": 122.8, "spacing": 0.1},
    "steady": {"start": 62.8, "end": None, "spacing": 0.2},
    "far_field": {"start": 62.8, "end": None, "spacing": 0.2},
    "steady_blocks": 4, "error_blocks": 10,
    "profile_positions": 50, "profile_window": 1.5e-3,
    "pdf_r": [1, 4, 10], "pdf_width": 0.5, "pdf_bins": 60,
    "phi_bin": 0.05, "phi_running": 1.0,
    "fabric_rings": [[0, 6.6], [6.6, 13.2], [13.2, 20]], "fabric_bins": 36, "fabric_partners": "all",
    "fabric_reading": "time_mean_tensor", "fabric_weight": "none",
    "force_bins": 40, "force_range": [1e-3, 20], "force_tail_from": 1.0,
    "force_partners": "disks", "force_r_range": None,
    "packing_snapshots": 30,
    "stress_snapshot": 62.8,
}

R_ATTRS = {"units": "1", "long_name": "radial position r = (r' - R_in) / d_small"}


def _var(dims, data, units, long_name, **extra):
    return xr.Variable(dims, np.asarray(data), {"units": units, "long_name": long_name, **extra})


def _kinematic_vars(run, s, ds):
    idx = select(run.time, s["kinematics"], "kinematics")
    r, vt, vr, spin = normalised(run, idx)
    width = s["profile_window"] / run.d_small
    centres = profiles.profile_positions(run.r_in, run.r_out, run.d_small, s["profile_positions"],
                                         s["profile_window"])
    ds.coords["r"] = xr.Variable("r", centres, {**R_ATTRS, "window_width": width})
    (m_vt, m_vr, m_s), (s_vt, s_vr, s_s), count = profiles.window_stats(r, [vt, vr, spin], centres, width / 2)
    cm = f"time: mean r: mean (interval: {width:.4g} window over disks)"
    cr = f"time: standard_deviation r: standard_deviation (interval: {width:.4g})"
    ds["vt_mean"] = _var("r", m_vt, "1", "mean tangential velocity v_t / (omega R)", cell_methods=cm)
    ds["vr_mean"] = _var("r", m_vr, "1", "mean radial velocity v_r / (omega R)", cell_methods=cm)
    ds["spin_mean"] = _var("r", m_s, "1", "mean spin s = -omega_z d_small / (2 omega R)", cell_methods=cm)
    ds["vt_rms"] = _var("r", s_vt, "1", "rms of v_t", cell_methods=cr)
    ds["vr_rms"] = _var("r", s_vr, "1", "rms of v_r", cell_methods=cr)
    ds["spin_rms"] = _var("r", s_s, "1", "rms of s", cell_methods=cr)
    ds["samples"] = _var("r", count, "1", "disk-snapshot samples in each window")
    for name, v in (("vt", vt), ("vr", vr), ("spin", spin)):
        blocks, _ = profiles.block_means(r, v, centres, width / 2, s["error_blocks"])
        ds[f"{name}_mean_err"] = _var("r", profiles.block_error(blocks), "1",
                                      f"standard error of {name}_mean from {s['error_blocks']} blocks of snapshots")

    # the same profile over the far-field window: every revolution after the first, so the
    # 6-revolution runs average revolutions 2-6 (1500 snapshots), where the far field's v_t
    # (~1e-4 of the wall speed) needs them; for a 2-revolution run it equals vt_mean
    fidx = select(run.time, s["far_field"], "far_field")
    rf, vtf, _, _ = normalised(run, fidx)
    (m_f,), _, _ = profiles.window_stats(rf, [vtf], centres, width / 2)
    ds["vt_mean_far"] = _var("r", m_f, "1", "mean tangential velocity v_t / (omega R), far-field window",
                             cell_methods=cm, snapshots=int(fidx.size))
    fblocks, _ = profiles.block_means(rf, vtf, centres, width / 2, s["error_blocks"])
    ds["vt_mean_far_err"] = _var("r", profiles.block_error(fblocks), "1",
                                 f"standard error of vt_mean_far from {s['error_blocks']} blocks of snapshots")

    sidx = select(run.time, s["steady"], "steady")
    rs_, vts, _, _ = normalised(run, sidx)
    vblocks, bounds = profiles.block_means(rs_, vts, centres, width / 2, s["steady_blocks"])
    t = run.time[sidx]
    last = np.minimum(bounds[1:], len(t)) - 1
    ds.coords["block"] = xr.Variable("block", np.arange(s["steady_blocks"]), {"units": "1", "long_name": "block of snapshots"})
    ds["block_start"] = _var("block", t[np.minimum(bounds[:-1], len(t) - 1)], "s", "first snapshot of the block (after shear start)")
    ds["block_end"] = _var("block", t[last], "s", "last snapshot of the block (after shear start)")
    ds["vt_block"] = _var(("block", "r"), vblocks, "1", "mean tangential velocity per block of snapshots",
                          cell_methods="time: mean (within block) r: mean")

    # distributions
    pdfs, counts = profiles.ring_pdfs(r, [vt, vr, spin], s["pdf_r"], s["pdf_width"], s["pdf_bins"])
    ds.coords["r_pdf"] = xr.Variable("r_pdf", np.asarray(s["pdf_r"], float),
                                     {**R_ATTRS, "ring_width": s["pdf_width"]})
    for name, label, (edges, dens) in zip(("vt", "vr", "spin"), ("v_t", "v_r", "s"), pdfs):
        dim = f"bin_{name}"
        ds.coords[dim] = xr.Variable(dim, 0.5 * (edges[1:] + edges[:-1]),
                                     {"units": "1", "long_name": f"{label} (bin centre)", "bounds": f"{dim}_bounds"})
        ds[f"{dim}_bounds"] = _var((dim, "nv"), np.stack([edges[:-1], edges[1:]], 1), "1", f"{label} bin edges")
        ds[f"pdf_{name}"] = _var(("r_pdf", dim), dens, "1", f"probability density of {label}",
                                 cell_methods="time: point r_pdf: point (ring of width pdf_width)")
    ds["pdf_count"] = _var("r_pdf", counts, "1", "samples in each distribution's ring")

    # area fraction from exact disk-ring overlaps, averaged over the kinematics snapshots
    rp = np.hypot(run.position[idx, :, 0], run.position[idx, :, 1])
    h = s["phi_bin"] * run.d_small
    nb = max(int(np.floor((run.r_out - run.r_in) / h)), 1)
    edges = run.r_in + np.arange(nb + 1) * h
    phi = packing.ring_area_fraction(rp, run.radius[None, :], edges)
    r_phi = (0.5 * (edges[1:] + edges[:-1]) - run.r_in) / run.d_small
    ds.coords["r_phi"] = xr.Variable("r_phi", r_phi, {**R_ATTRS, "bin_width": s["phi_bin"]})
    ds["phi"] = _var("r_phi", phi, "1", "area fraction of disks in the radial ring",
                     cell_methods="time: mean r_phi: mean (exact disk area in the ring)")
    ds["phi_running"] = _var("r_phi", packing.running_mean(phi, round(s["phi_running"] / s["phi_bin"])), "1",
                             "running average of phi", cell_methods=f"r_phi: mean (running, width {s['phi_running']})")
    return idx


def _contact_vars(run, s, ds):
    c = run.contacts
    # fabric
    fidx = select(run.time, s["fabric"], "fabric")
    F = fabric.mean_fabric(run.position, fidx, c, s["fabric_partners"])
    angle = fabric.major_axis_angle(F)
    rbar = ((np.hypot(run.position[fidx, :, 0], run.position[fidx, :, 1]).mean(0)) - run.r_in) / run.d_small
    reading, weight = s["fabric_reading"], s["fabric_weight"]
    if reading == "time_mean_tensor" and weight == "none":
        edges, hist, counts = fabric.angle_histograms(angle, rbar, s["fabric_rings"], s["fabric_bins"])
    else:
        edges, hist, counts = fabric.reading_histograms(run.position, fidx, c, run.r_in, run.d_small,
                                                        s["fabric_rings"], s["fabric_bins"], reading,
                                                        s["fabric_partners"], weight)
    rings = np.asarray(s["fabric_rings"], float)
    ds.coords["ring"] = xr.Variable("ring", np.arange(len(rings)), {"units": "1", "long_name": "radial ring of the fabric histogram"})
    ds["ring_bounds"] = _var(("ring", "nv"), rings, "1", "ring limits in r")
    ds.coords["angle"] = xr.Variable("angle", 0.5 * (edges[1:] + edges[:-1]),
                                     {"units": "degree", "long_name": "major-axis angle against the radial direction (counter-clockwise positive)"})
    ds["fabric_angle_hist"] = _var(("ring", "angle"), hist, "degree-1", "density of the fabric major-axis angle",
                                   cell_methods="time: mean (tensor per disk) disk: sum",
                                   fabric_reading=reading, fabric_weight=weight)
    ds["fabric_count"] = _var("ring", counts, "1", "samples in each ring (disks; disk-snapshots or contacts for the other readings)")
    ds["fabric_angle"] = _var("disk", angle, "degree", "major-axis angle of the disk's mean fabric tensor",
                              cell_methods="time: mean (tensor)")
    ds["fabric_r"] = _var("disk", rbar, "1", "mean normalised radius of the disk over the fabric window",
                          cell_methods="time: mean")
    for k, comp in enumerate(("rr", "rt", "tt")):
        ds[f"fabric_{comp}"] = _var("disk", F[k], "1", f"mean fabric tensor component {comp} (local polar frame)",
                                    cell_methods="time: mean")

    # force distribution over the forces window, disk-disk contacts
    gidx = select(run.time, s["forces"], "forces")
    parts = [forces.snapshot_forces(run, k, s["force_partners"], s["force_r_range"]) for k in gidx]
    fn = np.concatenate(parts) if parts else np.zeros(0)
    fn = fn[fn > 0]
    if fn.size:
        lo, hi = s["force_range"]
        fedges, dens, fmean, fcounts = forces.force_pdf(fn, lo, hi, s["force_bins"])
        b, b_err, n_tail = forces.tail_exponent(fn / fmean, s["force_tail_from"])
        ds.coords["f_bin"] = xr.Variable("f_bin", np.sqrt(fedges[1:] * fedges[:-1]),
                                         {"units": "1", "long_name": "f / <f> (geometric bin centre)", "bounds": "f_bin_bounds"})
        ds["f_bin_bounds"] = _var(("f_bin", "nv"), np.stack([fedges[:-1], fedges[1:]], 1), "1", "f/<f> bin edges")
        ds["force_pdf"] = _var("f_bin", dens, "1", "probability density of normalised normal contact force f/<f>",
                               cell_methods="time: point contact: point (all disk-disk contacts)",
                               force_partners=s["force_partners"],
                               force_r_range=json.dumps(s["force_r_range"]),
                               tail_exponent=-b, tail_exponent_err=b_err, tail_from=s["force_tail_from"],
                               tail_samples=n_tail, tail_model="p(x) ~ exp(tail_exponent x), maximum likelihood on x >= tail_from",
                               mean_force=fmean, mean_force_units="N", samples=int(fn.size))

    # one snapshot for Fig. 19: the contact snapshot nearest to stress_snapshot
    k = int(np.argmin(np.abs(run.time - s["stress_snapshot"])))
    sl = c.snapshot(k)
    pos = run.position[k]
    sig = stress.disk_stress(pos, run.radius, c, sl)
    ds["snap_x"] = _var("disk", pos[:, 0], "m", "disk x at the stress snapshot")
    ds["snap_y"] = _var("disk", pos[:, 1], "m", "disk y at the stress snapshot")
    ds["snap_radius"] = _var("disk", run.radius, "m", "disk radius")
    ds["snap_normal_stress"] = _var("disk", stress.normal_stress(sig), "N m-1",
                                    "mean normal stress -tr(sigma)/2 of the disk (2-D)", snapshot_time=float(run.time[k]))
    for a, b_ in ((0, 0), (0, 1), (1, 0), (1, 1)):
        comp = "xy"[a] + "xy"[b_]
        ds[f"snap_stress_{comp}"] = _var("disk", sig[:, a, b_], "N m-1", f"stress tensor component {comp} (compression negative)")
    p0, p1, cfn = stress.chains(pos, c, sl)
    ds["chain_x0"] = _var("chain", p0[:, 0], "m", "contact segment start x (disk i)")
    ds["chain_y0"] = _var("chain", p0[:, 1], "m", "contact segment start y (disk i)")
    ds["chain_x1"] = _var("chain", p1[:, 0], "m", "contact segment end x (disk j)")
    ds["chain_y1"] = _var("chain", p1[:, 1], "m", "contact segment end y (disk j)")
    ds["chain_fn"] = _var("chain", cfn, "N", "normal force of the contact")


def _packing_vars(run, s, ds):
    """Packing state (shearcell_analysis/packing_state.py) after compression and, averaged over
    packing_snapshots of the kinematics window, during shear: is the packing jammed?"""
    k_n = run.config.get("contact", {}).get("k_n")
    if k_n is None:     # a synthetic file without the kernel's resolved config: no forces to state
        return
    k_n = float(k_n)
    states = {}
    if "compressed_position" in run.scene:
        states["compressed"] = [packing_state.state(run.scene["compressed_position"], run.radius, run.walls,
                                                    k_n, run.d_small)]
    idx = select(run.time, s["kinematics"], "kinematics")
    n = int(s["packing_snapshots"])
    if n > 0:
        pick = idx[np.unique(np.linspace(0, len(idx) - 1, min(n, len(idx))).round().astype(int))]
        w_in, w_out = float(run.walls["inner"]["omega"]), float(run.walls["outer"]["omega"])
        states["sheared"] = [packing_state.state(run.position[k], run.radius, run.walls, k_n, run.d_small,
                                                 (w_in * run.time[k], w_out * run.time[k])) for k in pick]
    for phase, sts in states.items():
        when = ("after compression and relaxation, at the start of shear" if phase == "compressed" else
                f"mean over {len(sts)} snapshots of the kinematics window")
        for name, (units, long_name) in packing_state.STATE_VARS.items():
            ds[f"packing_{phase}_{name}"] = _var((), np.mean([st[name] for st in sts]), units,
                                                 f"{long_name}, {when}")


def _scene_vars(run, ds):
    for key, tag, what in (("initial_position", "0", "before compression (lattice fill)"),
                           ("compressed_position", "1", "after compression, at the start of shear")):
        if key in run.scene:
            p = run.scene[key]
            ds[f"scene_x{tag}"] = _var("disk", p[:, 0], "m", f"disk x {what}")
            ds[f"scene_y{tag}"] = _var("disk", p[:, 1], "m", f"disk y {what}")
    if "snap_radius" not in ds:
        ds["snap_radius"] = _var("disk", run.radius, "m", "disk radius")
    ds["species"] = _var("disk", run.species.astype(np.int32), "1", "species index (0 small, 1 large)")


def _observables(run, ds):
    for name, (t, v, unit) in run.observables.items():
        dim = "obs_time"
        if dim not in ds.coords:
            ds.coords[dim] = xr.Variable(dim, t, {"units": "s", "long_name": "time after the start of shear"})
        if len(t) == ds.sizes[dim]:
            ds[f"obs_{name}"] = _var(dim, v, unit, f"kernel observable {name}")


def _wall_attrs(run):
    out = {}
    for name, attrs in run.walls.items():
        out[name] = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in attrs.items()}
    return out


def reduce_run(path, settings=None, run_id="", profile=""):
    """The reduced Dataset of the run file at path."""
    s = {**PAPER_SETTINGS, **(settings or {})}
    run = read_run(path)
    ds = xr.Dataset()
    _kinematic_vars(run, s, ds)
    if run.contacts is not None:
        _contact_vars(run, s, ds)
    _packing_vars(run, s, ds)
    _scene_vars(run, ds)
    _observables(run, ds)
    ring, v_wall = run.drive
    ds.attrs.update({
        "title": "shearcell reduced run",
        "Conventions": "CF-1.8",
        "source": git_revision(),
        "kernel_version": run.creator_version,
        "run_id": run_id,
        "profile": profile,
        "config": json.dumps(run.config, sort_keys=True),
        "derived": json.dumps(run.derived, sort_keys=True),
        "walls": json.dumps(_wall_attrs(run), sort_keys=True),
        "reduce_settings": json.dumps(s, sort_keys=True),
        "spin_sign_convention": SPIN_SIGN_CONVENTION,
        "driving_ring": ring,
        "wall_speed": v_wall,
        "r_in": run.r_in,
        "r_out": run.r_out,
        "d_small": run.d_small,
        "n_disks": int(run.radius.size),
        "measured_phase": run.measured,
        "measured_start": run.measured_start,
        "has_contacts": int(run.contacts is not None),
    })
    return ds


def write_netcdf(ds, path, command):
    """Write atomically, compressed, with a CF `history` line naming `command` (contract)."""
    contract.write_dataset(ds, path, command)


__all__ = ["reduce_run", "write_netcdf", "ReductionError", "PAPER_SETTINGS", "polar"]
