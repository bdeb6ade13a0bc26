"""Snakemake script: the jamming scan's packing states, the rule's calibrated reference cell, a
table and a figure (docs/jammed.md)."""
import json
import logging
import os
from pathlib import Path

import _repo  # noqa: F401 (puts the repository root on sys.path)
from shearcell_analysis import jamming
from shearcell_analysis.contract import read_run
from workflow.lib import jamming_report

sm = snakemake  # noqa: F821 (the snakemake global)
logging.basicConfig(filename=sm.log[0], level=logging.INFO)
scan = sm.params.scan
criterion = scan["criterion"]
sheared_mu = [float(m) for m in scan["sheared_mu"]]
rows = []
for path in sm.input.runs:
    name = Path(path).parent.name
    mu_s, phi_s, seed_s = name[2:].replace("_phi", " ").replace("_s", " ").split()
    run = read_run(path)
    sheared = any(abs(float(mu_s) - m) < 1e-12 for m in sheared_mu)
    states = jamming.run_states(run, criterion, scan["shear"]["snapshots"]["start"] if sheared else None)
    counts = [int(s["count"]) for s in run.config["species"]]
    rows.append(jamming.seed_row(states, criterion, mu=float(mu_s), phi=float(phi_s), seed=int(seed_s),
                                 disks=int(run.radius.size), counts=counts,
                                 phi_geometric=float(run.derived["phi_geometric"])))
    logging.info("%s: %s", path, rows[-1])
    ratio = float(run.derived["phi_geometric"]) / float(run.derived["phi_paper"])
summary = jamming.summarise(rows, scan["calibrate_mu"])
# the literal reference cell's geometric phi: the paper's phi maps to it by the ratio every run states
phi, definition = sm.params.literal_fill
literal_phi = None
if phi is not None and rows:
    literal_phi = float(phi) if definition == "geometric" else float(phi) * ratio
if summary["calibrated"] is not None:
    at = [r for r in rows if r["mu"] == summary["calibrated"]["mu"] and r["phi"] == summary["calibrated"]["phi"]]
    summary["calibrated"]["counts"] = at[0]["counts"]
summary["criterion"] = criterion
summary["literal_phi_geometric"] = literal_phi
summary["rows"] = rows


def write(path, text):
    tmp = f"{path}.partial"
    Path(tmp).write_text(text)
    os.replace(tmp, path)


write(sm.output.json, json.dumps(summary, indent=1, sort_keys=True) + "\n")
write(sm.output.md, "# Jamming scan of the reference cell (docs/jammed.md)\n\n" + jamming_report.markdown(summary, criterion))
jamming_report.figure(summary, criterion, sm.output.png, literal_phi)
