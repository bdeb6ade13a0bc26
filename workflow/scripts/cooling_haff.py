"""Snakemake script: the cooling scene's runs against Haff's law (shearcell_analysis/haff.py):
each seed's T(t)/T0 with Haff's curve for the Enskog tau, the tau a line through the origin of
1/sqrt(T/T0) - 1 against t fits over the first two Haff times, and their ratio."""
import json
import logging
import os
from pathlib import Path

import numpy as np

import _repo  # noqa: F401 (puts the repository root on sys.path)
from shearcell_analysis import haff
from shearcell_analysis.contract import read_run

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sm = snakemake  # noqa: F821 (the snakemake global)
logging.basicConfig(filename=sm.log[0], level=logging.INFO)

rows, curves = [], []
for path in sm.input.runs:
    gas = haff.gas_of(read_run(path))
    t, temp = gas["time"], gas["temperature"]
    t0 = float(temp[0])
    theory = float(haff.tau(gas["e"], gas["sigma"], gas["density"], t0, gas["mass"]))
    window = (t > 0) & (t <= 2 * theory)
    fitted = haff.fitted_tau(t[window], temp[window] / t0)
    worst = float(np.max(np.abs(temp[window] / t0 / haff.law(t[window], theory) - 1)))
    rows.append({"run": path, "disks": gas["disks"], "e": gas["e"], "phi": gas["density"] * np.pi * gas["sigma"] ** 2 / 4,
                 "tau_enskog": theory, "tau_fitted": fitted, "ratio": fitted / theory, "worst_deviation": worst})
    curves.append((t / theory, temp / t0))
    logging.info("%s", rows[-1])

ratios = np.array([r["ratio"] for r in rows])
summary = {"runs": rows, "ratio_mean": float(ratios.mean()),
           "ratio_se": float(ratios.std(ddof=1) / np.sqrt(ratios.size)) if ratios.size > 1 else None,
           "window": "0 < t <= 2 tau_enskog"}


def write(path, text):
    tmp = Path(str(path) + ".partial")
    tmp.write_text(text)
    os.replace(tmp, path)


write(sm.output.json, json.dumps(summary, indent=1) + "\n")
se = f" ± {summary['ratio_se']:.3f}" if summary["ratio_se"] is not None else ""
lines = ["# The cooling scene against Haff's law", "",
         f"fitted tau / Enskog tau over {summary['window']}: **{summary['ratio_mean']:.3f}{se}** ({len(rows)} seeds)", "",
         "| run | disks | phi | e (integrated) | Enskog tau (s) | fitted tau (s) | ratio | largest deviation of T/T0 |",
         "|---|---|---|---|---|---|---|---|"]
for r in rows:
    lines.append(f"| {Path(r['run']).parent.name} | {r['disks']} | {r['phi']:.3f} | {r['e']:.4f} | {r['tau_enskog']:.3f} | "
                 f"{r['tau_fitted']:.3f} | {r['ratio']:.3f} | {r['worst_deviation']:.3f} |")
write(sm.output.md, "\n".join(lines) + "\n")

fig, ax = plt.subplots(figsize=(5, 3.6), layout="constrained")
for k, (x, y) in enumerate(curves):
    ax.plot(x, y, lw=1, alpha=0.7, label="kernel" if k == 0 else None)
x = np.linspace(0, max(float(c[0].max()) for c in curves), 200)
ax.plot(x, haff.law(x, 1.0), "k--", lw=1.2, label="Haff, Enskog tau")
ax.set_yscale("log")
ax.set_xlabel("t / tau (Enskog)")
ax.set_ylabel("T / T0")
ax.legend(frameon=False)
tmp = Path(str(sm.output.png) + ".partial.png")
fig.savefig(tmp, dpi=110)
os.replace(tmp, sm.output.png)
