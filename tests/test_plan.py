"""Studies expand into runs keyed by config hash: shared runs are simulated once."""
import pytest
from plan_helpers import merged, plan_of

from workflow.lib.plan import PlanError, run_id


def point(plan, study, value=None):
    for p in plan.studies[study].points:
        if value is None or p.value == pytest.approx(value):
            return p.run_id
    raise KeyError(value)


def test_paper_plan_shares_the_runs_it_should():
    plan = plan_of(merged())
    base, ref = point(plan, "base"), point(plan, "reference")
    assert point(plan, "mu", 0.44) == base
    assert point(plan, "alpha", 0.0) == base            # alpha = 0 is Eq. 4 with k_t = 0
    assert point(plan, "mu_bottom", 0.0) == base
    assert point(plan, "mu_bottom", 2e-5) == ref        # served by the long reference run
    assert point(plan, "phi", 0.811) == ref
    assert point(plan, "e_n", 0.3) != base              # gamma_n from e_n, not Table II's 0.19
    assert len(plan.runs) == 21
    assert plan.runs[ref]["output"]["snapshots"] == {"start": 62.8, "interval": 0.1, "count": 3000}
    assert plan.runs[ref]["output"]["contacts"] is True
    assert plan.runs[ref]["bottom_friction"]["mu"] == 2e-5
    assert plan.runs[point(plan, "reversed")]["walls"]["inner"]["omega"] == -0.1
    assert "gamma_n" not in plan.runs[point(plan, "e_n", 0.6)]["contact"]
    assert plan.runs[point(plan, "alpha", 0.5)]["contact"]["tangential_law"] == "spring"
    assert sorted(plan.figures) == list(range(1, 22))


def test_adding_a_value_adds_exactly_one_run():
    before = plan_of(merged())
    cfg = merged()
    cfg["studies"]["mu"]["parameter"]["values"].append(0.6)
    after = plan_of(cfg)
    assert set(after.runs) - set(before.runs) == {point(after, "mu", 0.6)}
    assert set(before.runs) <= set(after.runs)


def test_run_id_ignores_number_spelling():
    a = plan_of(merged({"kernel": {"contact": {"mu_disk": 1}}}))
    b = plan_of(merged({"kernel": {"contact": {"mu_disk": 1.0}}}))
    assert point(a, "base") == point(b, "base")
    assert run_id({"a": 1.0, "b": [2.0]}) == run_id({"b": [2.0], "a": 1.0})


def test_unknown_dotted_key_is_named():
    cfg = merged({"studies": {"outer": {"set": {"walls.outer.omegaa": 0.1}}}})
    with pytest.raises(PlanError, match=r"studies.outer.*omegaa"):
        plan_of(cfg)
