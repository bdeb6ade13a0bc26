"""One point of the trade-off sweep on the reference cell (docs/accuracy.md, part b).

Runs the kernel on the point's config, timing it (CPU seconds of the kernel process per
simulated second); a run the kernel refuses (exit 2) or stops as unstable (exit 3) is recorded
as such. A complete run is reduced with the project's reduction (shearcell_analysis.reduce) into
DIR/reduced/<id>.nc and DIR/studies/reference.nc (a single-run study), and every paper check
whose quantity reads only the `reference` study is evaluated on it (its quantity, not its
verdict). The run file is then deleted unless `keep_runs`; a digest of its trajectory stays,
so that settings that should not change the trajectory (skin, near_skin) can be compared bit
for bit.

python3 tradeoff_cell.py --kernel K --config DIR/config.json --reduce JSON --out DIR/status.json [--keep-run]
"""
from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _repo  # noqa: F401,E402
import tradeoff_kernel as tk  # noqa: E402
from shearcell_analysis import contract  # noqa: E402
from shearcell_analysis.reduce import reduce_run, write_netcdf  # noqa: E402
from shearcell_analysis.studies import make_study  # noqa: E402

REFERENCE = "reference"


def trajectory_digest(run):
    """SHA-256 of the snapshot positions, velocities and spins (the trajectory, not metadata)."""
    h = hashlib.sha256()
    for a in (run.position, run.velocity, run.omega):
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def reference_claims():
    """The claims whose quantity reads the `reference` study and nothing else."""
    from paper_checks.claims import load
    doc = load()
    out = []
    for c in doc["claims"]:
        args = c["quantity"].get("args", {})
        studies = set()
        for v in args.values():
            if isinstance(v, dict) and "study" in v:
                studies.add(v["study"])
        if "study" in args:
            studies.add(args["study"])
        if "path" in args:
            studies.add("file")
        if studies == {REFERENCE}:
            out.append(c)
    return out


def check_quantities(root):
    """{claim id: {verdict, ours, value, err}} of every reference-only claim on the study under
    root (paper_checks.checker.evaluate: the quantity and the verdict the report would give)."""
    from paper_checks.checker import evaluate
    from paper_checks.claims import load
    from paper_checks.results import Results
    res = Results(root)
    defaults = load()["defaults"]
    out = {}
    for c in reference_claims():
        o = evaluate(c, res, defaults)
        out[c["id"]] = {"verdict": o.verdict, "ours": o.ours, "reason": o.reason,
                        "value": _nums(o.value), "err": _nums(o.err)}
    return out


def _nums(x):
    if isinstance(x, (list, tuple)):
        return [_num(v) for v in x]
    return _num(x)


def _num(x):
    if x is None:
        return None
    try:
        x = float(x)
    except (TypeError, ValueError):
        return None
    return x if np.isfinite(x) else None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--kernel", required=True)
    ap.add_argument("--config", required=True)
    ap.add_argument("--reduce", required=True, help="reduce settings, JSON")
    ap.add_argument("--out", required=True)
    ap.add_argument("--keep-run", action="store_true")
    a = ap.parse_args(argv)
    point_dir = Path(a.out).parent
    cfg = json.loads(Path(a.config).read_text())
    v = None
    try:
        v = tk.validate(a.kernel, cfg, point_dir)
    except ValueError as err:
        status = {"status": "refused", "message": str(err)}
    else:
        r = tk.run(a.kernel, cfg, point_dir, "run")
        d = v["derived"]
        status = {"status": r.status(), "message": r.message if not r.ok else "", "cpu_s": r.cpu_s,
                  "wall_s": r.wall_s, "dt": d["dt"], "tc_over_dt": d["tc_over_dt"], "n_disks": d["n_disks"]}
        if r.ok:
            run = contract.read_run(r.out)
            # compression, relaxation and shear: the whole run
            total = float(run.measured_start) + float(d["shear_time"])
            status.update({"simulated_s": total, "cost": r.cpu_s / total,
                           "ns_per_particle_step": 1e9 * r.cpu_s / (total / d["dt"] * d["n_disks"]),
                           "trajectory_digest": trajectory_digest(run)})
            settings = json.loads(a.reduce)
            rid = point_dir.name
            (point_dir / "reduced").mkdir(exist_ok=True)
            (point_dir / "studies").mkdir(exist_ok=True)
            reduced = point_dir / "reduced" / f"{rid}.nc"
            ds = reduce_run(r.out, settings, run_id=rid, profile="tradeoff")
            write_netcdf(ds, reduced, f"workflow/scripts/tradeoff_cell.py {r.out} -> {reduced}")
            desc = {"name": REFERENCE, "figures": [], "description": f"trade-off point {rid}",
                    "parameter": None, "values": [None], "run_ids": [rid]}
            study = make_study([reduced], desc)
            write_netcdf(study, point_dir / "studies" / f"{REFERENCE}.nc",
                         f"workflow/scripts/tradeoff_cell.py study of {reduced}")
            status["checks"] = check_quantities(point_dir)
            if not a.keep_run:
                r.out.unlink()
    Path(a.out).write_text(json.dumps(status, indent=1, sort_keys=True) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
