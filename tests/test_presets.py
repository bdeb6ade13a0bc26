"""Named numerical presets (fast, paper, converged): what each resolves to, that an explicit key
wins over it, and that an unknown name is refused naming the key (docs/accuracy.md)."""
import pytest
import yaml
from conftest import ROOT, snakemake
from plan_helpers import merged, plan_of

from workflow.lib.plan import PlanError, build_plan
from workflow.lib.presets import PRESETS
from plan_helpers import KERNEL_SCHEMA

TRADEOFF = yaml.safe_load((ROOT / "config" / "tradeoff.yaml").read_text())


def numerics_of(plan):
    return {rid: cfg.get("numerics", {}) for rid, cfg in plan.runs.items()}


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_each_preset_resolves_to_its_keys_in_every_run(name):
    plan = plan_of(merged({"preset": name}))
    want = {k.split(".", 1)[1]: v for k, v in PRESETS[name].items()}
    for rid, num in numerics_of(plan).items():
        assert {k: num.get(k) for k in want} == want, rid


def test_the_stated_settings():
    # paper: Table II (velocity Verlet, t_c/dt = 60); converged: the sweep's reference setting
    assert PRESETS["paper"] == {"numerics.integrator": "verlet", "numerics.tc_over_dt": 60.0}
    conv = TRADEOFF["converged"]
    assert PRESETS["converged"] == {"numerics.integrator": conv["integrator"],
                                    "numerics.tc_over_dt": float(conv["tc_over_dt"])}
    # fast: a measured point of the sweep, cheaper than paper's
    fast = PRESETS["fast"]
    assert fast["numerics.integrator"] in TRADEOFF["integrators"]
    assert fast["numerics.tc_over_dt"] in TRADEOFF["tc_over_dt"]
    assert fast["numerics.tc_over_dt"] < PRESETS["paper"]["numerics.tc_over_dt"]


def test_paper_yaml_runs_are_the_runs_of_its_explicit_keys():
    # config/paper.yaml says `preset: paper`; its runs (and ids) are those of the explicit keys
    by_name = plan_of(merged())
    explicit = plan_of(merged({"preset": None, "kernel": {"numerics": {"tc_over_dt": 60, "integrator": "verlet"}}}))
    assert sorted(by_name.runs) == sorted(explicit.runs)
    assert by_name.runs == explicit.runs


def test_preset_changes_every_run_id():
    paper, fast = plan_of(merged()), plan_of(merged({"preset": "fast"}))
    assert len(paper.runs) == len(fast.runs)
    assert not set(paper.runs) & set(fast.runs)


def test_an_explicit_key_wins():
    plan = plan_of(merged({"preset": "converged", "kernel": {"numerics": {"tc_over_dt": 30}}}))
    for rid, num in numerics_of(plan).items():
        assert num["tc_over_dt"] == 30.0 and num["integrator"] == "verlet", rid
    # a study's set wins too, for its own runs only
    plan = plan_of(merged({"preset": "converged", "studies": {"base": {"set": {"numerics.integrator": "gear"}}}}))
    base = plan.studies["base"].points[0].run_ids
    for rid, num in numerics_of(plan).items():
        assert num["integrator"] == ("gear" if rid in base else "verlet"), rid
        assert num["tc_over_dt"] == 200.0
    # numerics.dt given: no t_c/dt is added (the two are exclusive)
    plan = plan_of(merged({"preset": "fast", "kernel": {"numerics": {"dt": 2e-5}}}))
    for rid, num in numerics_of(plan).items():
        assert num["dt"] == 2e-5 and "tc_over_dt" not in num, rid


def test_no_preset_leaves_the_kernel_defaults():
    plan = plan_of(merged({"preset": None}))
    for rid, num in numerics_of(plan).items():
        assert "tc_over_dt" not in num and "integrator" not in num, rid


def test_an_unknown_preset_is_refused_naming_the_key():
    with pytest.raises(Exception, match="preset"):
        plan_of(merged({"preset": "fastest"}))
    # the plan alone (a config that skipped validation) refuses it too, naming key and choices
    from workflow.lib.plan import validated
    from plan_helpers import SCHEMA
    cfg, written = validated(merged(), SCHEMA)
    cfg["preset"] = "fastest"
    with pytest.raises(PlanError, match=r"preset: unknown preset 'fastest' \(the presets are converged, fast, paper\)"):
        build_plan(cfg, KERNEL_SCHEMA, written)


def test_workflow_refuses_an_unknown_preset_before_any_job(workdir):
    res = snakemake(["figures", "-n", "--cores", "1", "--config", "preset=fastest"], workdir, timeout=300)
    text = res.stdout + res.stderr
    assert res.returncode != 0
    assert "preset" in text and "fastest" in text, text[-2000:]
    assert not (workdir / "results").exists()


def test_workflow_takes_a_preset_by_name(workdir):
    res = snakemake(["figures", "-n", "--cores", "1", "--config", "preset=fast"], workdir, timeout=300)
    assert res.returncode == 0, (res.stdout + res.stderr)[-2000:]
    fast = plan_of(merged({"preset": "fast"}))
    out = res.stdout + res.stderr
    for rid in fast.runs:
        assert f"results/runs/{rid}/run.h5" in out


KERNEL = ROOT / "build" / "bin" / "shearcell"


def kernel_resolved(tmp_path, cfg):
    import json
    import subprocess
    path = tmp_path / "config.json"
    path.write_text(json.dumps(cfg))
    res = subprocess.run([str(KERNEL), "validate", str(path)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    out["numerics"].pop("preset", None)
    return out


@pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built (./install.sh)")
@pytest.mark.parametrize("name", sorted(PRESETS))
def test_kernel_preset_resolves_as_the_workflow_expands_it(tmp_path, name):
    # a hand-written kernel config with numerics.preset runs what the workflow's `preset` writes
    from workflow.lib.presets import apply_preset

    def set_path(cfg, dotted, value):
        *head, last = dotted.split(".")
        for k in head:
            cfg = cfg.setdefault(k, {})
        cfg[last] = value

    by_kernel = kernel_resolved(tmp_path, {"numerics": {"preset": name}})
    by_workflow = kernel_resolved(tmp_path, apply_preset({}, name, set_path))
    assert by_kernel == by_workflow
    # and a preset is not a no-op: the setting differs from the kernel's own defaults
    if name != "paper":
        assert by_kernel["numerics"]["dt"] != kernel_resolved(tmp_path, {})["numerics"]["dt"]


def test_workflow_presets_are_the_kernels_table():
    # the workflow reads them from the generated kernel schema; the kernel binary, built from
    # numerics/presets.hpp, is the source
    import json
    import subprocess
    kernel = ROOT / "build" / "bin" / "shearcell"
    if not kernel.exists():
        pytest.skip("build/bin/shearcell not built (./install.sh)")
    live = json.loads(subprocess.run([str(kernel), "schema", "--json"], capture_output=True, text=True,
                                     check=True).stdout)
    table = live["properties"]["numerics"]["properties"]["preset"]["x-presets"]
    assert table == PRESETS