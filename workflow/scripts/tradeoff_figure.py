"""The trade-off figure: error against cost, one curve per integrator (docs/accuracy.md).

x: cost, CPU seconds of the kernel per simulated second of the reference cell at that setting.
Panels: the head-on collision's largest e_n error (Table II's contact), the elastic gas's energy
drift, and the reference cell's three profile norms and its paper checks' median z against the
converged run; the cell panels draw the seed-to-seed noise floor as a band (min to max over
pairs of converged seeds, its mean dashed). Each point is labelled with its t_c/dt; settings
that were refused (exit 2) or went unstable (exit 3) are listed under the panels.

python3 tradeoff_figure.py tradeoff.json OUT.png OUT.pdf
"""
from __future__ import annotations

import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402,F401
import numpy as np  # noqa: E402

COLORS = {"verlet": "tab:blue", "gear": "tab:orange", "euler": "tab:green"}
MARKERS = {"verlet": "o", "gear": "s", "euler": "^"}


def main(argv):
    src, png, pdf = argv
    res = json.loads(open(src, encoding="utf-8").read())
    tc = res["config"]
    seed0 = tc["cell"]["seeds"][0]
    cell = {(r["integrator"], r["ratio"]): r for r in res["cell"] if not r["variant"] and r["seed"] == seed0}
    cost = {k: r["cost"] for k, r in cell.items() if r["status"] == "ok"}
    first_case = list(tc["collision"])[0]
    coll = {(c["integrator"], float(c["tc_over_dt"])): c["cases"][first_case] for c in res["collision"]}
    gas = {(g["integrator"], float(g["tc_over_dt"])): g for g in res["gas"]
           if "-skin" not in g["id"] and "-near" not in g["id"]}
    nf = res["noise_floor"]["norms"]

    panels = [
        ("collision", f"head-on collision ({first_case}): largest |e_n error|", None),
        ("gas", "elastic gas: RMS energy drift", None),
        ("vt_log", "cell: RMS of Δlog10 v_t, shear zone", "vt_log"),
        ("spin", "cell: RMS of Δs", "spin"),
        ("phi", "cell: RMS of Δφ(r)", "phi"),
        ("checks", "cell: paper checks, median |Δ| / seed sd", None),
    ]
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5), constrained_layout=True)
    failed = []
    for ax, (what, title, band) in zip(axes.flat, panels):
        for integ in tc["integrators"]:
            xs, ys, labels = [], [], []
            for ratio in tc["tc_over_dt"]:
                key = (integ, float(ratio))
                if key not in cost:
                    continue
                r = cell[key]
                if what == "collision":
                    p = coll.get(key)
                    y = p.get("e_n_error_max") if p and p["status"] == "ok" else None
                elif what == "gas":
                    p = gas.get(key)
                    y = p.get("energy_drift_rms") if p and p["status"] == "ok" else None
                elif what == "checks":
                    y = r.get("check_z_median")
                else:
                    y = r["norms"][what]
                if y is None or not y > 0:
                    continue
                xs.append(cost[key])
                ys.append(y)
                labels.append(f"{ratio:g}")
            if xs:
                o = np.argsort(xs)
                ax.plot(np.asarray(xs)[o], np.asarray(ys)[o], marker=MARKERS[integ], color=COLORS[integ], label=integ)
                for x, y, t in zip(xs, ys, labels):
                    ax.annotate(t, (x, y), textcoords="offset points", xytext=(3, 3), fontsize=7, color=COLORS[integ])
        if band:
            ax.axhspan(nf[band]["min"], nf[band]["max"], color="0.85", label="seed noise (min–max)")
            ax.axhline(nf[band]["mean"], color="0.5", ls="--", lw=1)
        if what == "checks":
            ax.axhline(1.0, color="0.5", ls="--", lw=1, label="one seed sd")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("cost: kernel CPU s per simulated s")
        ax.grid(True, which="both", alpha=0.3)
    axes.flat[0].legend(fontsize=8)
    axes.flat[2].legend(fontsize=8)
    for (integ, ratio), r in sorted(cell.items()):
        if r["status"] != "ok":
            failed.append(f"{integ} t_c/dt = {ratio:g}: {r['status']}")
    note = f"{res['name']}; CPU: {res['cpu_model']}; labels: t_c/dt"
    if failed:
        note += "\nnot run: " + "; ".join(failed)
    fig.suptitle("Speed/accuracy trade of the integrators\n" + note, fontsize=9)
    fig.savefig(png, dpi=110)
    fig.savefig(pdf)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
