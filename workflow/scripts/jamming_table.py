"""Snakemake script: the packing state after compression of every jamming-scan run, as a table."""
import json
import logging

import numpy as np

import _repo  # noqa: F401 (puts the repository root on sys.path)
from shearcell_analysis import packing_state
from shearcell_analysis.contract import read_run

sm = snakemake  # noqa: F821 (the snakemake global)
logging.basicConfig(filename=sm.log[0], level=logging.INFO)
rows = []
for path in sm.input.runs:
    run = read_run(path)
    cfg = run.config
    area = np.pi * (run.r_out ** 2 - run.r_in ** 2)
    st = packing_state.state(run.scene["compressed_position"], run.radius, run.walls,
                             float(cfg["contact"]["k_n"]), run.d_small)
    rows.append({"mu": cfg["contact"]["mu_disk"], "disks": int(run.radius.size),
                 "phi_geometric": float(np.sum(np.pi * run.radius ** 2) / area),
                 **{k: v for k, v in st.items() if not k.startswith("band_")}})
    logging.info("%s: %s", path, rows[-1])
rows.sort(key=lambda r: (-r["mu"], r["phi_geometric"]))
with open(sm.output.json, "w") as fh:
    json.dump(rows, fh, indent=1)
lines = ["# Jamming scan: the packing after compression (shearcell_analysis/packing_state.py)", "",
         "| mu | disks | geometric phi | Z | load-bearing | no contact | mean overlap / d | load on outer ring (N/m) |",
         "|---|---|---|---|---|---|---|---|"]
for r in rows:
    lines.append(f"| {r['mu']:g} | {r['disks']} | {r['phi_geometric']:.4f} | {r['Z']:.2f} | {r['load_fraction']:.2f} | "
                 f"{r['no_contact_fraction']:.2f} | {r['overlap_mean']:.2e} | {r['load_outer']:.3g} |")
with open(sm.output.md, "w") as fh:
    fh.write("\n".join(lines) + "\n")
