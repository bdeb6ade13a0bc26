"""Snakemake script: the candidate preparations of Table II's cell, each measured as the jamming
scan measures (docs/jammed.md): after compression, after one revolution and through revolution 2;
does any of them make 2911 disks load-bearing by the rule?"""
import json
import logging
import os
from pathlib import Path

import numpy as np

import _repo  # noqa: F401 (puts the repository root on sys.path)
from shearcell_analysis import jamming
from shearcell_analysis.contract import read_run

sm = snakemake  # noqa: F821 (the snakemake global)
logging.basicConfig(filename=sm.log[0], level=logging.INFO)
criterion = sm.params.scan["criterion"]
start = sm.params.scan["shear"]["snapshots"]["start"]
by_name = {}
for path in sm.input.runs:
    name, seed = Path(path).parent.name.rsplit("_s", 1)
    run = read_run(path)
    states = jamming.run_states(run, criterion, start)
    row = jamming.seed_row(states, criterion, seed=int(seed), disks=int(run.radius.size))
    # after one revolution: the first snapshot of the sheared run (the end of revolution 1)
    row["one_revolution"] = {k: states["sheared"][0][k] for k in jamming.STATE_NUMBERS}
    by_name.setdefault(name, []).append(row)
    logging.info("%s: %s", path, row)


def mean_se(values):
    v = np.asarray(values, float)
    return [float(v.mean()), float(v.std(ddof=1) / np.sqrt(v.size)) if v.size > 1 else None]


out = []
for name, spec in sm.params.candidates.items():
    rows = by_name.get(name, [])
    entry = {"name": name, "description": spec["description"], "set": spec.get("set") or {}, "seeds": len(rows),
             "disks": sorted({r["disks"] for r in rows}),
             "passing": int(sum(r["sheared_passes"] for r in rows)),
             "rest_passing": int(sum(r["rest_passes"] for r in rows))}
    for phase in ("rest", "one_revolution", "sheared_min"):
        entry[phase] = {k: mean_se([r[phase][k] for r in rows]) for k in jamming.STATE_NUMBERS}
    entry["jams"] = bool(rows) and entry["passing"] == len(rows)
    out.append(entry)


def pm(ms, fmt):
    m, se = ms
    return fmt.format(m) + ("" if se is None else " ± " + fmt.format(se))


lines = ["# Candidate preparations of Table II's 2911 disks (docs/jammed.md)", "",
         f"Measured as the jamming scan measures: disks at r ≥ {criterion['r_min']:g}; a seed passes when its "
         "compressed state and every snapshot of revolution 2 meet the rule.", "",
         "| candidate | what | seeds | Z after compression | rattlers after compression | outer-ring load (N/m) "
         "| Z after one revolution | rattlers after one revolution | outer-ring load after one revolution "
         "| least load-bearing in revolution 2 | seeds passing | jams it |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|"]
for e in out:
    r, o, s = e["rest"], e["one_revolution"], e["sheared_min"]
    lines.append("| " + " | ".join([
        f"`{e['name']}`", e["description"], str(e["seeds"]),
        pm(r["Z"], "{:.2f}"), pm([1 - r["load_fraction"][0], r["load_fraction"][1]], "{:.2f}"), pm(r["load_outer"], "{:.2e}"),
        pm(o["Z"], "{:.2f}"), pm([1 - o["load_fraction"][0], o["load_fraction"][1]], "{:.2f}"), pm(o["load_outer"], "{:.2e}"),
        pm(s["outside_load_fraction"], "{:.2f}"), f"{e['passing']} of {e['seeds']}", "**yes**" if e["jams"] else "no"]) + " |")


def write(path, text):
    tmp = f"{path}.partial"
    Path(tmp).write_text(text)
    os.replace(tmp, path)


write(sm.output.json, json.dumps({"criterion": criterion, "candidates": out}, indent=1, sort_keys=True) + "\n")
write(sm.output.md, "\n".join(lines) + "\n")
