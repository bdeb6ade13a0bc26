"""The jamming scan's table and figure from its summary (shearcell_analysis.jamming.summarise):
results/readings/jamming.{md,png}, and the copy in docs/jammed.md (docs/data/jamming.json)."""
from __future__ import annotations

import numpy as np

# the literal reading's reference cell: Table II's 2511 + 400 disks (geometric phi 0.8038)
TABLE_II_DISKS = 2911


def _pm(ms, digits=3, sci=False):
    m, se = ms
    f = (lambda x: f"{x:.2e}") if sci else (lambda x: f"{x:.{digits}f}")
    return f(m) if not np.isfinite(se) else f"{f(m)} ± {f(se)}"


def markdown(summary, criterion):
    """The scan as Markdown: one row per (mu, phi), rest and sheared, and the rule's outcome."""
    c = criterion
    lines = [
        "| μ | geometric φ | disks | seeds | Z at rest | load-bearing at rest (r ≥ {r}) | outer-ring load at rest (N/m) "
        "| sheared, revolution 2: least load-bearing (r ≥ {r}) | least Z of the backbone | least outer-ring load (N/m) "
        "| seeds passing (rest; sheared) |".format(r=c["r_min"]),
        "|---|---|---|---|---|---|---|---|---|---|---|"]
    for e in summary["points"]:
        disks = "/".join(str(d) for d in e["disks"])
        row = [f"{e['mu']:g}", f"{e['phi_geometric']:.4f}", disks, str(e["seeds"]),
               _pm(e["rest"]["Z"], 2), _pm(e["rest"]["outside_load_fraction"], 2),
               _pm(e["rest"]["load_outer"], sci=True)]
        if "sheared_min" in e:
            row += [_pm(e["sheared_min"]["outside_load_fraction"], 2), _pm(e["sheared_min"]["outside_Z_backbone"], 2),
                    _pm(e["sheared_min"]["load_outer"], sci=True),
                    f"{e['rest_passing']}; {e['sheared_passing']}"]
        else:
            row += ["—", "—", "—", f"{e['rest_passing']}; —"]
        lines.append("| " + " | ".join(row) + " |")
    lines += ["", "Onset of the criterion per seed (the smallest φ from which the seed passes at every larger φ):", "",
              "| μ | phase | φ per seed | φ_J (mean ± SE over seeds) | seeds without an onset |", "|---|---|---|---|---|"]
    for o in summary["onsets"]:
        per = ", ".join("—" if v is None else f"{v:g}" for v in o["per_seed"].values())
        pj = "—" if o["phi_J"] is None else _pm((o["phi_J"], o["phi_J_se"] if o["phi_J_se"] is not None else np.nan), 4)
        lines.append(f"| {o['mu']:g} | {o['phase']} | {per} | {pj} | {o['seeds_without_onset']} |")
    cal = summary["calibrated"]
    lines.append("")
    if cal is None:
        lines.append("**Calibrated reference cell: none** — at no φ of the grid does every seed stay load-bearing "
                     "through revolution 2 from there on.")
    else:
        lines.append(f"**Calibrated reference cell: geometric φ = {cal['phi_geometric']:.4f}, "
                     f"{'/'.join(str(d) for d in cal['disks'])} disks** (μ = {cal['mu']:g}; the smallest φ from "
                     f"which all {cal['seeds']} seeds pass at every larger φ).")
    return "\n".join(lines) + "\n"


def figure(summary, criterion, path, literal_phi=None):
    """Z, load-bearing fraction outside the shear zone and outer-ring load against geometric phi,
    seed bands (mean ± SE), at rest for every mu and sheared (least over revolution 2)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), constrained_layout=True)
    quantities = (("outside_Z", "Z (disks at r ≥ {r})", False),
                  ("outside_load_fraction", "load-bearing fraction (r ≥ {r})", False),
                  ("load_outer", "load on the outer ring (N/m)", True))
    mus = sorted({e["mu"] for e in summary["points"]}, reverse=True)
    for ax, (q, label, log) in zip(axes, quantities):
        for mu, colour in zip(mus, ("C0", "C1", "C2", "C3")):
            pts = [e for e in summary["points"] if e["mu"] == mu]
            phi = np.array([e["phi_geometric"] for e in pts])
            for phase, style, what in (("rest", "-", "at rest"), ("sheared_min", "--", "sheared, least in rev. 2")):
                if not all(phase in e for e in pts):
                    continue
                m = np.array([e[phase][q][0] for e in pts])
                se = np.nan_to_num(np.array([e[phase][q][1] for e in pts]))
                if log:
                    m = np.maximum(m, 1e-12)
                ax.plot(phi, m, style, color=colour, marker="o", ms=3, label=f"μ = {mu:g}, {what}")
                ax.fill_between(phi, np.maximum(m - se, 1e-12) if log else m - se, m + se, color=colour, alpha=0.2)
        thr = {"outside_load_fraction": criterion["load_fraction"], "load_outer": criterion["load_outer"]}.get(q)
        if thr is not None:
            ax.axhline(thr, color="k", lw=0.8, ls=":")
        if literal_phi is not None:
            ax.axvline(literal_phi, color="grey", lw=0.8, ls="-.")
        cal = summary["calibrated"]
        if cal is not None:
            ax.axvline(cal["phi_geometric"], color="k", lw=0.8)
        if log:
            ax.set_yscale("log")
        ax.set_xlabel("geometric packing fraction φ")
        ax.set_ylabel(label.format(r=criterion["r_min"]))
    axes[0].legend(fontsize=7)
    fig.suptitle("Jamming scan of the reference cell (seed bands ± 1 SE; dash-dot: Table II's 2911 disks; "
                 "solid: the calibrated cell)", fontsize=9)
    tmp = f"{path}.partial.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    import os
    os.replace(tmp, path)
