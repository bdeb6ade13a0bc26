"""The jammed reading's overlay (config/readings/jammed.yaml) from the jamming scan's summary
(results/readings/jamming.json, kept as docs/data/jamming.json): the reference cell at the
calibrated disk count, and every φ of the paper's study mapped as the text maps 0.811, N ∝ φ
(docs/jammed.md). Written by a program so that the count in the overlay is the scan's.

    python3 -m workflow.lib.jammed_overlay docs/data/jamming.json config/paper.yaml > config/readings/jammed.yaml
"""
from __future__ import annotations

import json
import sys

import yaml

PAPER_PHI = 0.811     # the paper's φ of Table II's 2911 disks: the kernel's `paper` definition


def scale(summary):
    """N_J / 2911: the calibrated geometric φ over the geometric φ of Table II's cell."""
    cal = summary.get("calibrated")
    if not cal:
        raise ValueError("the scan has no calibrated reference cell: at no φ of its grid does every seed pass")
    return float(cal["phi"]) / float(summary["literal_phi_geometric"])


def overlay(summary, phi_values):
    """The overlay as a dict: kernel.fill.phi for the reference cell (and every study made from
    it), and the φ study's cases, its labels kept."""
    s = scale(summary)
    return {
        "kernel": {"fill": {"phi": PAPER_PHI * s, "phi_definition": "paper"}},
        "studies": {"phi": {"parameter": {"cases": [
            {"value": float(v), "set": {"fill.phi": float(v) * s}} for v in phi_values]}}},
    }


def header(summary):
    cal = summary["calibrated"]
    disks = "/".join(str(d) for d in cal["disks"])
    counts = " + ".join(str(c) for c in cal.get("counts", []))
    return (
        "# The jammed reading (docs/jammed.md): every study of the paper with the reference cell that the\n"
        "# rule of docs/jammed.md, fixed before any check was looked at, calibrates from the jamming scan:\n"
        f"# the smallest disk count from which every seed stays load-bearing through revolution 2 outside\n"
        f"# the shear zone, {disks} disks ({counts}; geometric phi {cal['phi_geometric']:.4f}, scan grid point\n"
        f"# {cal['phi']:g}, mu = {cal['mu']:g}, {cal['seeds']} seeds: docs/data/jamming.json). Every phi of the paper's\n"
        "# study maps by the rule the text uses for 0.811 (N proportional to phi): its label stays, the\n"
        "# kernel gets phi * N_J / 2911. Nothing else changes: Table II, walls, protocol, schedules, seeds,\n"
        "# reductions, checks and their bounds.\n"
        "# Generated: python3 -m workflow.lib.jammed_overlay docs/data/jamming.json config/paper.yaml\n"
        "# Run it in a checkout of its own (its results/ tree is the jammed reading's):\n"
        "#   snakemake --cores all all --configfile config/paper.yaml config/readings/jammed.yaml\n")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[0]) as fh:
        summary = json.load(fh)
    with open(argv[1]) as fh:
        paper = yaml.safe_load(fh)
    values = paper["studies"]["phi"]["parameter"]["values"]
    sys.stdout.write(header(summary) + yaml.safe_dump(overlay(summary, values), sort_keys=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
