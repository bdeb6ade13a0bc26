"""The workflow's estimate before the first simulation and its count of simulations done
(workflow/lib/estimate.py, workflow/rules/estimate.smk)."""
import json
import re
import sys
import textwrap

import pytest
from conftest import snakemake

from workflow.lib import estimate as est

VALIDATED = {"derived": {"n_disks": 100, "dt": 1e-4, "shear_time": 9.0}, "protocol": {"relax_time": 1.0}}


def test_particle_steps_are_disks_times_relaxation_and_shear_over_dt():
    assert est.particle_steps(VALIDATED) == pytest.approx(100 * 10.0 / 1e-4)


def test_wall_time_is_the_longest_first_schedule_over_the_cores():
    assert est.wall_seconds([4, 3, 3, 2], 2) == 6
    assert est.wall_seconds([3, 3, 2, 2, 2], 2) == 7     # greedy, as a scheduler is: not the optimal 6
    assert est.wall_seconds([3, 3, 2, 2, 2], 1) == 12
    assert est.wall_seconds([5, 1, 1], 8) == 5          # more cores than runs: the longest run
    assert est.wall_seconds([], 4) == 0


def _fake_validate(tmp_path, n_disks=100):
    """A kernel whose `validate` reports what estimate reads: n_disks from the config's seed."""
    k = tmp_path / "kernel.py"
    k.write_text(textwrap.dedent(f"""\
        #!{sys.executable}
        import json, sys
        cfg = json.load(open(sys.argv[2]))
        cfg.setdefault("protocol", {{}}).setdefault("relax_time", 1.0)
        cfg["derived"] = {{"n_disks": {n_disks}, "dt": 1e-4, "shear_time": 9.0 * cfg.get("revs", 1)}}
        print(json.dumps(cfg))
        """))
    k.chmod(0o755)
    return k


def test_estimate_from_the_kernels_validate_and_a_recorded_speed(tmp_path):
    kernel = _fake_validate(tmp_path)
    configs = {"aaaa-s1": {"revs": 1}, "aaaa-s2": {"revs": 1}, "bbbb-s1": {"revs": 3}}
    e = est.estimate(sorted(configs), 5, configs, kernel, cores=2, root=tmp_path,
                     environ={est.ENV_NS: "10"})
    # particle-steps: 100 disks x (1 + 9 revs) s / 1e-4 s
    steps = {"aaaa-s1": 1e7, "aaaa-s2": 1e7, "bbbb-s1": 100 * 28 / 1e-4}
    assert e.particle_steps == pytest.approx(sum(steps.values()))
    assert e.core_s == pytest.approx(sum(steps.values()) * 1e-8)
    assert e.wall_s == pytest.approx(max(steps["bbbb-s1"], 2e7) * 1e-8)
    text = est.describe(e)
    assert "3 simulations (the plan has 5)" in text and "on 2 free cores" in text and est.ENV_NS in text


def test_the_recorded_speed_comes_from_the_books_numbers(tmp_path):
    (tmp_path / "docs" / "data").mkdir(parents=True)
    (tmp_path / "docs" / "data" / "numbers.json").write_text(json.dumps(
        {"main_job": {"ns_per_particle_step_cpu": 12.5}, "source": {"profile": "paper", "cpu": "Some CPU"}}))
    ns, where = est.ns_per_particle_step(tmp_path, environ={})
    assert ns == 12.5 and "docs/data/numbers.json" in where and "Some CPU" in where


def test_without_a_kernel_it_says_why_there_is_no_time(tmp_path):
    e = est.estimate(["aaaa-s1"], 1, {"aaaa-s1": {}}, tmp_path / "none", cores=2, root=tmp_path,
                     environ={est.ENV_NS: "10"})
    assert e.wall_s is None and "not built yet" in est.describe(e)


def test_progress_counts_the_simulate_jobs_done_of_the_total():
    said = []
    p = est.Progress(said.append, planned=3, configs={"a-s1": {}, "b-s1": {}}, kernel="/nonexistent", cores=lambda: 2,
                     pending=lambda: ["a-s1", "b-s1"], dryrun=False)
    p({"level": "run_info", "msg": "Job stats ..."})
    p({"level": "job_info", "name": "simulate", "jobid": 4})
    p({"level": "job_info", "name": "reduce_run", "jobid": 5})
    p({"level": "job_info", "name": "simulate", "jobid": 6})
    p({"level": "job_finished", "jobid": 5})
    p({"level": "job_finished", "jobid": 4})
    p({"level": "job_finished", "jobid": 6})
    assert said[0].startswith("shearcell: this run makes 2 simulations (the plan has 3)")
    assert said[1:] == ["shearcell: simulations 1 of 2 done", "shearcell: simulations 2 of 2 done"]


def test_the_workflow_says_it_before_the_first_simulation_and_counts_them(workdir, tmp_path):
    """A real run of two simulations (the fake kernel) on the smoke config, and a dry run of
    the whole smoke DAG: the estimate comes before any job, the count after each simulation."""
    kernel = workdir / "tests" / "fake_kernel.py"
    plan = snakemake(["all", "-n", "--cores", "2", "--configfile", "config/smoke.yaml",
                      "--config", f"kernel_bin={kernel}"], workdir, timeout=300)
    out = plan.stdout + plan.stderr
    assert plan.returncode == 0, out[-3000:]
    n = int(re.search(r"^simulate\s+(\d+)", out, re.M).group(1))
    said = re.search(r"shearcell: this run makes (\d+) simulations \(the plan has (\d+)\)", out)
    assert said and int(said.group(1)) == n == int(said.group(2)), out[-3000:]
    assert out.index("shearcell: this run makes") < out.index("rule simulate:")
    assert "simulations 1 of" not in out                        # a dry run counts nothing done
    targets = sorted(set(re.findall(r"results/runs/[0-9a-f]{12}-s\d+/run\.h5", out)))[:2]
    res = snakemake([*targets, "--cores", "2", "--configfile", "config/smoke.yaml",
                     "--config", f"kernel_bin={kernel}"], workdir, timeout=600)
    out = res.stdout + res.stderr
    assert res.returncode == 0, out[-3000:]
    assert "shearcell: this run makes 2 simulations" in out
    assert "shearcell: simulations 1 of 2 done" in out and "shearcell: simulations 2 of 2 done" in out
