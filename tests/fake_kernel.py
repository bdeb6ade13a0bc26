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
from synthetic import sheared_run  # noqa: E402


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
    sheared_run(out + ".partial", config, times, contacts=config["output"].get("contacts", False), seed=seed)
    os.replace(out + ".partial", out)
    print("fake kernel: done", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
