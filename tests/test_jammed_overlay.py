"""config/readings/jammed.yaml is what workflow/lib/jammed_overlay.py makes of the jamming scan
kept in docs/data/jamming.json (the rule of docs/jammed.md), and it plans what the rule says:
the reference cell at the calibrated count, every phi of the paper's study mapped with it
(N proportional to phi), nothing else changed."""
import json
import subprocess

import pytest
import yaml
from conftest import ROOT
from plan_helpers import merged, plan_of

from workflow.lib import jammed_overlay
from workflow.lib.plan import load_yaml

KERNEL = ROOT / "build" / "bin" / "shearcell"
SUMMARY = ROOT / "docs" / "data" / "jamming.json"
OVERLAY = ROOT / "config" / "readings" / "jammed.yaml"


def _generated():
    summary = json.loads(SUMMARY.read_text())
    paper = yaml.safe_load((ROOT / "config" / "paper.yaml").read_text())
    values = paper["studies"]["phi"]["parameter"]["values"]
    return summary, jammed_overlay.header(summary) + yaml.safe_dump(jammed_overlay.overlay(summary, values), sort_keys=False)


def test_the_overlay_is_generated_from_the_kept_scan():
    _, text = _generated()
    assert OVERLAY.read_text() == text, ("config/readings/jammed.yaml is stale: python3 -m workflow.lib.jammed_overlay "
                                         "docs/data/jamming.json config/paper.yaml > config/readings/jammed.yaml")


def test_the_calibrated_point_follows_the_rule_from_the_kept_rows():
    """Recomputed from the seeds' rows: the smallest phi from which every seed passes sheared at
    every larger phi of the grid (docs/jammed.md)."""
    summary = json.loads(SUMMARY.read_text())
    mu = summary["calibrated"]["mu"]
    rows = [r for r in summary["rows"] if r["mu"] == mu]
    phis = sorted({r["phi"] for r in rows})
    passing = {p: all(r["sheared_passes"] for r in rows if r["phi"] == p) for p in phis}
    assert all(len([r for r in rows if r["phi"] == p]) >= 3 for p in phis), "fewer than 3 seeds at a point"
    onset = None
    for p in reversed(phis):
        if not passing[p]:
            break
        onset = p
    assert onset == summary["calibrated"]["phi"]


def test_reference_and_phi_study_move_together_and_nothing_else():
    summary = json.loads(SUMMARY.read_text())
    s = jammed_overlay.scale(summary)
    paper = plan_of(merged({}))
    jammed = plan_of(merged(load_yaml(str(OVERLAY))))
    ref = jammed.runs[jammed.studies["reference"].points[0].run_id]
    assert ref["fill"]["phi"] == pytest.approx(jammed_overlay.PAPER_PHI * s, rel=1e-12)
    assert ref["fill"]["phi_definition"] == "paper"
    phis = [jammed.runs[p.run_id]["fill"]["phi"] for p in jammed.studies["phi"].points]
    labels = [p.value for p in jammed.studies["phi"].points]
    assert phis == pytest.approx([v * s for v in labels], rel=1e-12)
    assert set(jammed.studies) == set(paper.studies)
    for name, study in jammed.studies.items():
        assert len(study.points) == len(paper.studies[name].points), name
        for a, b in zip(study.points, paper.studies[name].points):
            ra, rb = dict(jammed.runs[a.run_id]), dict(paper.runs[b.run_id])
            ra.pop("fill"), rb.pop("fill")
            assert ra == rb, f"{name}: the jammed reading changes more than the fill"


@pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built (./install.sh)")
def test_the_kernel_fills_the_jammed_reference_with_the_calibrated_count(tmp_path):
    summary = json.loads(SUMMARY.read_text())
    jammed = plan_of(merged(load_yaml(str(OVERLAY))))
    cfg = tmp_path / "reference.json"
    cfg.write_text(json.dumps(jammed.runs[jammed.studies["reference"].points[0].run_id]))
    out = subprocess.run([str(KERNEL), "validate", str(cfg)], capture_output=True, text=True, check=True)
    assert [json.loads(out.stdout)["derived"]["n_disks"]] == summary["calibrated"]["disks"]
