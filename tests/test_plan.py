"""Studies expand into runs keyed by config hash: shared runs are simulated once."""
import pytest
from plan_helpers import merged, plan_of

from workflow.lib.plan import PlanError, run_id
from workflow.lib.presets import preset_keys


# config/paper.yaml with one seed per point everywhere (the sharing tests count runs)
ONE_SEED = {"seeds": 1, "studies": {"reference": {"seeds": None}, "reversed": {"seeds": None}}}


def point(plan, study, value=None):
    for p in plan.studies[study].points:
        if value is None or p.value == pytest.approx(value):
            return p.run_id
    raise KeyError(value)


def test_paper_plan_shares_the_runs_it_should():
    plan = plan_of(merged(ONE_SEED))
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


def test_adding_a_value_adds_exactly_its_seeds_runs():
    before = plan_of(merged())
    cfg = merged()
    cfg["studies"]["mu"]["parameter"]["values"].append(0.6)
    after = plan_of(cfg)
    new = seeds_of(after, "mu", 0.6)
    assert set(after.runs) - set(before.runs) == set(new.run_ids)
    assert len(new.run_ids) == cfg["seeds"]
    assert set(before.runs) <= set(after.runs)


def test_run_id_ignores_number_spelling():
    a = plan_of(merged(ONE_SEED, {"kernel": {"contact": {"mu_disk": 1}}}))
    b = plan_of(merged(ONE_SEED, {"kernel": {"contact": {"mu_disk": 1.0}}}))
    assert point(a, "base") == point(b, "base")
    assert run_id({"a": 1.0, "b": [2.0]}) == run_id({"b": [2.0], "a": 1.0})


def test_unknown_dotted_key_is_named():
    cfg = merged({"studies": {"outer": {"set": {"walls.outer.omegaa": 0.1}}}})
    with pytest.raises(PlanError, match=r"studies.outer.*omegaa"):
        plan_of(cfg)


def _keys(d, prefix=""):
    out = set()
    for k, v in d.items():
        out.add(prefix + k)
        if isinstance(v, dict):
            out |= _keys(v, prefix + k + ".")
    return out


def test_run_configs_hold_only_what_the_config_sets():
    """The kernel fills its own defaults: a run config holds the workflow config's kernel
    section, the study's overrides and the schedule, never a default copied from the schema."""
    cfg = merged()
    written = _keys(cfg["kernel"]) | {"output", "output.snapshots", "output.snapshots.start",
                                       "output.snapshots.interval", "output.snapshots.count",
                                       "output.contacts", "protocol.shear_revolutions"}
    written |= set(preset_keys(cfg["preset"]))       # the config's `preset: paper` sets these
    plan = plan_of(merged())
    for rid, run in plan.runs.items():
        for study in plan.studies.values():
            if study.parameter:
                written |= {k for k in study.parameter["keys"]}
        extra = {k for k in _keys(run) if not any(k == w or w.startswith(k + ".") for w in written)}
        set_by_studies = {k for s in merged()["studies"].values() for k in s.get("set", {})}
        set_by_studies |= {k for s in merged()["studies"].values()
                           for c in s.get("parameter", {}).get("cases", []) for k in c.get("set", {})}
        assert extra <= set_by_studies, (rid, extra - set_by_studies)
    base = plan.runs[point(plan, "base")]
    for default_only in ("gravity", "density", "height", "scene"):
        assert default_only not in base
    assert "checkpoint_interval" not in base["output"] and "skin" not in base["numerics"]
    assert base["contact"]["k_n"] == 352.1            # set by paper.yaml: kept


def test_a_named_run_serves_a_point_only_if_its_schedule_covers_it():
    """A long study (contacts, 6 revolutions) from a named run on the short schedule must not
    be served by that short run without contacts."""
    cfg = merged({"runs": {"plain": {"schedule": "short", "set": {}}},
                  "studies": {"longer": {"figures": [], "from": "plain", "schedule": "long"}}})
    plan = plan_of(cfg)
    rid = point(plan, "longer")
    assert rid != point(plan, "base")
    assert plan.runs[rid]["output"]["contacts"] is True
    assert plan.runs[rid]["protocol"]["shear_revolutions"] == 6
    # the other way round is still shared: a short point from the long reference run
    assert point(plan, "phi", 0.811) == point(plan, "reference")


def test_schedule_covers():
    from workflow.lib.plan import schedule_covers
    long = {"shear_revolutions": 6, "snapshots": {"start": 62.8, "interval": 0.1, "count": 3000}, "contacts": True}
    short = {"shear_revolutions": 2, "snapshots": {"start": 62.8, "interval": 0.2, "count": 300}, "contacts": False}
    assert schedule_covers(long, short) and not schedule_covers(short, long)
    assert not schedule_covers(long, {**short, "shear_revolutions": 7})
    off_grid = {**short, "snapshots": {"start": 62.85, "interval": 0.2, "count": 300}}
    assert not schedule_covers(long, off_grid)
    finer = {**short, "snapshots": {"start": 62.8, "interval": 0.05, "count": 10}}
    assert not schedule_covers(long, finer)
    too_late = {**short, "snapshots": {"start": 62.8, "interval": 0.2, "count": 1600}}
    assert not schedule_covers(long, too_late)


def test_a_misspelt_study_name_is_refused_by_name():
    cfg = merged({"studies": {"reversd": {"set": {"walls.inner.omega": -1.0}}}})
    with pytest.raises(PlanError, match=r"studies\.reversd: unknown study"):
        plan_of(cfg)
    # a study the overlay defines completely is a new study
    plan = plan_of(merged({"studies": {"mine": {"figures": [], "from": "base", "set": {"seed": 7}}}}))
    assert plan.runs[point(plan, "mine")]["seed"] == 7


def test_figure_numbers_beyond_the_paper_are_allowed():
    plan = plan_of(merged({"studies": {"base": {"figures": [4, 22]}}}))
    assert plan.figures[22] == ["base"]


def seeds_of(plan, study, value=None):
    for p in plan.studies[study].points:
        if value is None or p.value == pytest.approx(value):
            return p
    raise KeyError(value)


def test_seeds_make_independent_runs_sharing_the_point_hash():
    plan = plan_of(merged(ONE_SEED, {"seeds": 3}))
    p = seeds_of(plan, "mu", 1.0)
    assert p.seeds == [1, 2, 3] and len(set(p.run_ids)) == 3
    assert [plan.runs[r]["seed"] for r in p.run_ids] == [1, 2, 3]
    assert [r.rsplit("-s", 1)[1] for r in p.run_ids] == ["1", "2", "3"]   # the id ends in the seed
    assert len({r.rsplit("-s", 1)[0] for r in p.run_ids}) == 1           # one hash per point
    # the seeds differ in nothing but the seed
    a, b = (dict(plan.runs[r]) for r in p.run_ids[:2])
    a.pop("seed"), b.pop("seed")
    assert a == b
    # shared runs stay shared seed by seed: mu = 0.44 is the base run, seed for seed
    assert seeds_of(plan, "mu", 0.44).run_ids == seeds_of(plan, "base").run_ids
    assert len(plan.runs) == 3 * 21


def test_per_study_seeds_and_the_reference_serving_fewer_seeds():
    plan = plan_of(merged({"seeds": 4, "studies": {"reference": {"seeds": 2}, "reversed": {"seeds": 2}}}))
    ref = seeds_of(plan, "reference")
    assert len(ref.run_ids) == 2
    # mu_bottom = 2e-5 has 4 seeds: the first two are the 6-revolution reference runs, the
    # others 2-revolution runs of their own (no extra 6-revolution runs)
    mb = seeds_of(plan, "mu_bottom", 2e-5)
    assert mb.run_ids[:2] == ref.run_ids and mb.seeds == [1, 2, 3, 4]
    assert [plan.run_schedule[r] for r in mb.run_ids] == ["long", "long", "short", "short"]
    assert seeds_of(plan, "phi", 0.811).run_ids[:2] == ref.run_ids
    longs = [r for r, s in plan.run_schedule.items() if s == "long"]
    assert len(longs) == 4                       # reference and reversed, 2 seeds each


def test_seed_offset_draws_another_seed_set():
    a = plan_of(merged(ONE_SEED, {"seeds": 2}))
    b = plan_of(merged(ONE_SEED, {"seeds": 2, "seed_offset": 100}))
    assert seeds_of(b, "mu", 1.0).seeds == [101, 102]
    assert not set(a.runs) & set(b.runs)
    assert len(a.runs) == len(b.runs)


def test_one_seed_is_todays_plan():
    plan = plan_of(merged(ONE_SEED))
    assert all(len(p.run_ids) == 1 and p.seeds == [1] for s in plan.studies.values() for p in s.points)
    assert len(plan.runs) == 21


def test_the_half_seeds_overlay_runs_the_first_half_of_the_defaults_seeds():
    from plan_helpers import ROOT, load_yaml
    full = plan_of(merged())
    half = plan_of(merged(load_yaml(str(ROOT / "config" / "seeds_half.yaml"))))
    assert 2 * len(half.runs) == len(full.runs)
    # all but the points served by the reference's runs beyond its 3 seeds are the default's runs
    assert len(set(half.runs) - set(full.runs)) <= 4
    assert half.studies["reference"].points[0].seeds == [1, 2, 3]
    assert full.studies["reference"].points[0].seeds == [1, 2, 3, 4, 5, 6]
