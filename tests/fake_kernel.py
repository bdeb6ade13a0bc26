#!/usr/bin/python3
"""Stand-in for build/bin/shearcell with the same CLI, writing synthetic.sheared_run output.

Lets the workflow's DAG, reductions and figures be tested end to end in seconds, with or
without a kernel: `snakemake --config kernel_bin=tests/fake_kernel.py ...`.
"""
import json
import os
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from synthetic import base_config, sheared_run, write_run  # noqa: E402


def sliding_disks(out, config, times):
    """A particles scene (claim 2's one-disk run): each disk slides at its start velocity and is
    stopped by Eq. 7's constant deceleration mu_bottom g."""
    mu_g = float(config.get("bottom_friction", {}).get("mu", 0.0)) * 9.81
    ps = config["particles"]
    p0 = np.array([p["position"] for p in ps], float)
    v0 = np.array([p.get("velocity", [0.0, 0.0]) for p in ps], float)
    speed0 = np.linalg.norm(v0, axis=1)
    unit = np.divide(v0, speed0[:, None], out=np.zeros_like(v0), where=speed0[:, None] > 0)
    t = np.asarray(times, float)[:, None]
    stop = np.where(mu_g > 0, speed0 / max(mu_g, 1e-300), np.inf)[None, :]
    tt = np.minimum(t, stop)
    speed = np.maximum(speed0[None, :] - mu_g * t, 0.0)
    travelled = speed0[None, :] * tt - 0.5 * mu_g * tt ** 2
    pos = p0[None] + travelled[..., None] * unit[None]
    vel = speed[..., None] * unit[None]
    radius = np.array([p["radius"] for p in ps], float)
    write_run(out, t[:, 0], pos, vel, np.zeros(pos.shape[:2]), radius, np.zeros(len(ps), int),
              {**base_config(), **config}, shear_start=0.0)


def main(argv):
    if len(argv) < 2 or argv[0] not in ("run", "validate"):
        print("usage: fake_kernel.py run CONFIG.json -o OUT.h5", file=sys.stderr)
        return 2
    config = json.loads(Path(argv[1]).read_text())
    if argv[0] == "validate":
        print(json.dumps({**config, "derived": {"t_c": 2.45e-3, "e_n": 0.28}}))
        return 0
    out = argv[argv.index("-o") + 1]
    snaps = config["output"]["snapshots"]
    times = snaps["start"] + snaps["interval"] * np.arange(snaps["count"])
    print(f"fake kernel: {len(times)} snapshots -> {out}", file=sys.stderr)
    seed = config.get("seed", 1) + int(1000 * config.get("bottom_friction", {}).get("mu", 0) * 1e3)
    if config.get("scene") == "particles":
        sliding_disks(out + ".partial", config, times)
    else:
        sheared_run(out + ".partial", config, times, contacts=config["output"].get("contacts", False), seed=seed)
    os.replace(out + ".partial", out)
    print("fake kernel: done", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
