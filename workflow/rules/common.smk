# Planning (config -> runs and study points) and the input functions of every rule.
import json
import re
import sys
from glob import glob
from pathlib import Path

sys.path.insert(0, str(Path(workflow.basedir).parent))
from workflow.lib.plan import PlanError, build_plan, load_yaml, validated  # noqa: E402

SCHEMAS = Path(workflow.basedir) / "schemas"
# The workflow's own defaults are filled in; the kernel section stays as written (the kernel
# fills its defaults itself), and the studies as written let a misspelt study name be refused.
config, WRITTEN = validated(config, SCHEMAS / "config.schema.yaml")
KERNEL_BIN = config["kernel_bin"]
KERNEL_SCHEMA = load_yaml(str(SCHEMAS / "kernel.schema.yaml"))
try:
    PLAN = build_plan(config, KERNEL_SCHEMA, WRITTEN)
except PlanError as err:
    raise WorkflowError(f"config: {err}") from None

# Every job runs with SHEARCELL_WORKFLOW_JOB set to this directory, which its processes inherit:
# how a later run tells a killed workflow's jobs from any other process (workflow/lib/recovery.py).
def _job_prefix():
    import os
    import shlex
    job = shlex.quote(os.path.realpath(os.getcwd())).replace("{", "{{").replace("}", "}}")
    return f"set -euo pipefail; export SHEARCELL_WORKFLOW_JOB={job}; "


shell.prefix(_job_prefix())

RUN_IDS = sorted(PLAN.runs)
STUDY_NAMES = sorted(PLAN.studies)
STOP_RUN = "results/checks/bottom_stop/run.h5"
RESULT_FILES = [f"results/runs/{rid}/run.h5" for rid in RUN_IDS] + [STOP_RUN]
# every sealed file the plan makes and reads again (workflow/lib/integrity.py); the readings'
# run files join from readings_plan.smk
SEALED_FILES = (RESULT_FILES + [f"results/reduced/{rid}.nc" for rid in RUN_IDS]
                + [f"results/studies/{s}.nc" for s in STUDY_NAMES])


def recover_and_check(sealed):
    """The two things a run does before its DAG stands (docs/workflow.md, "Faults"): undo what a
    killed workflow left (workflow/lib/recovery.py), then set aside every damaged sealed file
    (workflow/lib/integrity.py). A dry run says what a run would do and changes nothing."""
    from snakemake.common import Mode
    from snakemake.logging import logger
    from workflow.lib import integrity, recovery

    if workflow.mode != Mode.default:   # a cluster job's own Snakemake: the main process did it
        return
    dry = bool(getattr(logger, "dryrun", False))
    recovery.recover(".", dry_run=dry, say=logger.warning)
    for path, problem in integrity.damaged(sealed).items():
        if dry:
            logger.warning(f"{problem}\n  a run without -n moves it to {path}.damaged and makes it again")
        else:
            moved = integrity.set_aside(path, problem)
            logger.warning(f"{problem}\n  moved to {moved}: it is made again")


def damage_log(path):
    """[the damage log of a sealed file] if one was written, else []: an input of the job that
    reads the file, so that a damaged file is remade (workflow/lib/integrity.py)."""
    from workflow.lib.integrity import damage_log as log_of

    log = log_of(path)
    return [log] if Path(log).exists() else []


def damage_logs(paths):
    return [log for p in paths for log in damage_log(p)]


def _figure_scripts():
    scripts = {}
    for path in sorted(glob("figures/fig[0-9][0-9]_*.py")):
        scripts[int(Path(path).name[3:5])] = path
    return scripts


FIGURE_SCRIPTS = _figure_scripts()
for _name, _study in PLAN.studies.items():
    for _n in _study.figures:
        if int(_n) not in FIGURE_SCRIPTS:
            raise WorkflowError(f"config: studies.{_name}.figures: Fig. {_n} has no script "
                                f"figures/fig{int(_n):02d}_<name>.py (scripts: {sorted(FIGURE_SCRIPTS)})")
FIGURES = sorted(PLAN.figures)
FIGURE_FILES = expand("results/figures/fig{n:02d}.{ext}", n=FIGURES, ext=["pdf", "png"])


def _alternatives(names):
    return "|".join(re.escape(str(n)) for n in names) or "(?!)"


# Only what the plan knows: a target naming another study, figure or run is refused by name
# ("No rule to produce results/studies/mu_botom.nc") instead of failing inside a rule.
wildcard_constraints:
    study=_alternatives(STUDY_NAMES),
    n=_alternatives(f"{n:02d}" for n in FIGURES),
    run_id=_alternatives(RUN_IDS),


def kernel_sources():
    """What the `shearcell` binary is built from, and so what can change a result: a change
    here rebuilds the kernel and, by mtime, reruns every simulation. The kernel's unit tests
    (kernel/tests/, their own CMakeLists.txt), its fuzzers (kernel/fuzz/) and the folder
    READMEs are not compiled into the binary and rerun nothing (tests/test_rerun_triggers.py)."""
    files = [f for f in glob("kernel/src/**/*", recursive=True)
             if Path(f).is_file() and not f.endswith(".md")]
    build = ["CMakeLists.txt"] + glob("cmake/*.cmake")
    return sorted(files) + sorted(f for f in build if Path(f).exists())


def analysis_sources():
    """The reduction code (the contract package included): editing it re-reduces (never
    re-simulates)."""
    return sorted(glob("shearcell_analysis/**/*.py", recursive=True))


def figure_helpers():
    """What every figure script reads besides its studies: the helper modules, and the table of
    how the paper drew each figure (paper_checks/claims.yaml `figures`: its scale, its curves).
    Editing either redraws the figures."""
    return sorted(f for f in glob("figures/_*.py")) + ["paper_checks/claims.yaml"]


def run_config_text(wildcards):
    return json.dumps(PLAN.runs[wildcards.run_id], indent=2, sort_keys=True)


def run_runtime(wildcards):
    table = config["resources"]["simulate_runtime_min"]
    return table.get(PLAN.run_schedule[wildcards.run_id], 60)


def run_threads(wildcards):
    # a run given numerics.threads (docs/speed.md, "Two cores") holds that many cores
    return int(PLAN.runs[wildcards.run_id].get("numerics", {}).get("threads", 1))


def study_reduced(wildcards):
    return [f"results/reduced/{rid}.nc" for rid in PLAN.study_runs(wildcards.study)]


def study_reduced_damage(wildcards):
    return damage_logs(study_reduced(wildcards))


def study_description(wildcards):
    return study_description_of(wildcards.study)


def study_description_of(name):
    """Everything make_study needs besides the files: parameter, values, figures, runs."""
    s = PLAN.studies[name]
    return json.dumps({
        "name": s.name,
        "figures": s.figures,
        "description": s.description,
        "parameter": s.parameter,
        "values": [p.value for p in s.points],
        "run_ids": [p.run_ids for p in s.points],
        "seeds": [p.seeds for p in s.points],
    }, sort_keys=True)


def figure_studies(wildcards):
    return {name: f"results/studies/{name}.nc" for name in PLAN.figures[int(wildcards.n)]}


def figure_damage(wildcards):
    return damage_logs(figure_studies(wildcards).values())


def figure_script(wildcards):
    return FIGURE_SCRIPTS[int(wildcards.n)]


def figure_study_args(wildcards, input):
    return " ".join(f"--study {name}={input[name]}" for name in PLAN.figures[int(wildcards.n)])


def figure_runs(n):
    return sorted({rid for name in PLAN.figures[n] for rid in PLAN.study_runs(name)})

# The interpreter that runs snakemake (/usr/bin/python3) sees the apt packages; a pyenv
# python3 on PATH may not, so figure scripts are started with this one explicitly.
PYTHON = sys.executable


def page_description():
    return json.dumps({
        f"{n:02d}": {
            "script": FIGURE_SCRIPTS[n],
            "studies": PLAN.figures[n],
            "runs": figure_runs(n),
        }
        for n in FIGURES
    }, sort_keys=True)
