"""config/readings/*.yaml: each reading is an overlay on config/paper.yaml that validates, plans,
and changes what it says it changes (docs/readings.md)."""
from pathlib import Path

import pytest
from conftest import ROOT
from plan_helpers import merged, plan_of

from workflow.lib.plan import load_yaml

READINGS = sorted((ROOT / "config" / "readings").glob("*.yaml"))


def test_there_are_readings():
    assert len(READINGS) >= 10


@pytest.mark.parametrize("path", READINGS, ids=lambda p: Path(p).stem)
def test_reading_validates_and_plans(path):
    overlay = load_yaml(str(path))
    plan = plan_of(merged(overlay))
    assert set(plan.studies) >= {"mu", "phi", "reference", "e_n", "alpha"}


def kernel_runs(overlay):
    plan = plan_of(merged(overlay))
    return plan, [plan.runs[p.run_id] for s in plan.studies.values() for p in s.points]


@pytest.mark.parametrize("name, offset", [("bumps_sunk", -0.0005), ("bumps_proud", 0.001)])
def test_bump_readings_move_every_bump(name, offset):
    _, runs = kernel_runs(load_yaml(str(ROOT / "config" / "readings" / f"{name}.yaml")))
    assert runs and all(r["walls"][w]["bump_offset"] == offset for r in runs for w in ("inner", "outer"))


def test_phi_geometric_changes_only_the_phi_study():
    paper, _ = kernel_runs({})
    geo, _ = kernel_runs(load_yaml(str(ROOT / "config" / "readings" / "phi_geometric.yaml")))
    for name, study in geo.studies.items():
        same = [p.run_id for p in study.points] == [p.run_id for p in paper.studies[name].points]
        assert same == (name != "phi"), name
    assert all(geo.runs[p.run_id]["fill"]["phi_definition"] == "geometric" for p in geo.studies["phi"].points)


def test_reduce_readings_leave_the_runs_alone():
    paper, _ = kernel_runs({})
    for path in READINGS:
        overlay = load_yaml(str(path))
        if set(overlay) == {"reduce"}:
            plan, _ = kernel_runs(overlay)
            assert sorted(plan.runs) == sorted(paper.runs), path.name


def test_steady_long_adds_one_long_study_and_moves_no_other_run():
    paper, _ = kernel_runs({})
    plan, _ = kernel_runs(load_yaml(str(ROOT / "config" / "readings" / "steady_long.yaml")))
    (point,) = plan.studies["steady_long"].points
    assert len(point.run_ids) == 2
    for rid in point.run_ids:
        cfg = plan.runs[rid]
        assert cfg["protocol"]["shear_revolutions"] == 12 and cfg["output"]["contacts"] is False
        assert cfg["bottom_friction"]["mu"] == 2.0e-5
    new = set(plan.runs) - set(paper.runs)
    assert new == set(point.run_ids)
