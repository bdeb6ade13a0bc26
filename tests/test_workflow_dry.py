"""The DAG of config/paper.yaml, and configs refused before any job runs."""
import re

import yaml
from conftest import snakemake
from plan_helpers import merged, plan_of


def test_paper_dry_run_lists_every_simulation(workdir):
    res = snakemake(["all", "-n", "--cores", "2"], workdir, timeout=300)
    assert res.returncode == 0, res.stderr + res.stdout
    out = res.stdout + res.stderr
    # the "Job stats" table: job, count, min threads, max threads
    counts = dict(re.findall(r"^(\w+)\s+(\d+)\s+\d+\s+\d+\s*$", out, re.M))
    plan = plan_of(merged())
    # 19 two-revolution points and 2 six-revolution runs, config/paper.yaml's seeds each
    assert int(counts["simulate"]) == len(plan.runs) == sum(
        len(p.run_ids) for s in plan.studies.values() for p in s.points) - _shared(plan)
    assert int(counts["build_kernel"]) == 1                 # a fresh clone builds the kernel
    assert int(counts["reduce_run"]) == len(plan.runs) and int(counts["make_study"]) == 9
    assert int(counts["figure"]) == 21 and int(counts["page"]) == 1 and int(counts["checks"]) == 1
    for rid in plan.runs:
        assert f"results/runs/{rid}/run.h5" in out


def _shared(plan):
    """Study points' runs that another point (or study) already has."""
    seen, dup = set(), 0
    for s in plan.studies.values():
        for p in s.points:
            for r in p.run_ids:
                dup += r in seen
                seen.add(r)
    return dup


def _refused(workdir, override, *needles):
    (workdir / "bad.yaml").write_text(yaml.safe_dump(override))
    res = snakemake(["figures", "-n", "--cores", "1", "--configfile", "bad.yaml"], workdir, timeout=300)
    text = res.stdout + res.stderr
    assert res.returncode != 0
    for n in needles:
        assert n in text, text[-2000:]
    assert not (workdir / "results").exists()


def test_unknown_key_is_refused(workdir):
    _refused(workdir, {"kernel": {"contact": {"mu_dsk": 0.1}}}, "mu_dsk")


def test_bad_value_is_refused(workdir):
    _refused(workdir, {"reduce": {"profile_positions": -3}}, "profile_positions", "-3")


def test_bad_study_key_is_refused(workdir):
    _refused(workdir, {"studies": {"mu": {"parameter": {"keys": ["contact.mu_dsk"]}}}}, "studies.mu", "mu_dsk")


def test_misspelt_study_name_is_refused(workdir):
    # an overlay that misspells `reversed` once made a new study, quietly, with the defaults
    _refused(workdir, {"studies": {"reversd": {"set": {"walls.inner.omega": -1.0}}}},
             "studies.reversd: unknown study")


def test_figure_without_a_script_is_refused_with_its_study(workdir):
    _refused(workdir, {"studies": {"base": {"figures": [4, 22]}}}, "studies.base.figures: Fig. 22 has no script")


def test_unknown_targets_are_refused_by_name(workdir):
    for target in ("results/studies/mu_botom.nc", "results/figures/fig23.png", "results/reduced/0123456789ab.nc"):
        res = snakemake([target, "-n", "--cores", "1"], workdir, timeout=300)
        assert res.returncode != 0 and target in res.stdout + res.stderr, (res.stdout + res.stderr)[-2000:]


def test_lint_leaves_only_the_software_environment(workdir):
    """`snakemake --lint`: the one lint left asks for a conda environment or container per
    rule, which this project does not have (its software is Debian's, install.sh; the
    Snakefile header and docs/workflow.md say why). Any other lint fails this test."""
    import json
    res = snakemake(["--lint", "json"], workdir, timeout=300)
    report = json.loads(res.stdout)
    assert report["snakefiles"] == []
    titles = {lint["title"] for rule in report["rules"] for lint in rule["lints"]}
    assert titles == {"Specify a conda environment or container for each rule."}, titles


def test_a_run_on_two_threads_holds_two_cores(workdir):
    # numerics.threads in the kernel config: the simulate job reserves that many cores
    (workdir / "threads.yaml").write_text(yaml.safe_dump({"kernel": {"numerics": {"threads": 2}}}))
    res = snakemake(["all", "-n", "--cores", "4", "--configfile", "config/paper.yaml", "threads.yaml"], workdir,
                    timeout=300)
    assert res.returncode == 0, res.stderr + res.stdout
    stats = {m[0]: (int(m[1]), int(m[2])) for m in
             re.findall(r"^(\w+)\s+\d+\s+(\d+)\s+(\d+)\s*$", res.stdout + res.stderr, re.M)}
    assert stats["simulate"] == (2, 2)
