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

RUN_IDS = sorted(PLAN.runs)
STUDY_NAMES = sorted(PLAN.studies)
STOP_RUN = "results/checks/bottom_stop/run.h5"
RESULT_FILES = [f"results/runs/{rid}/run.h5" for rid in RUN_IDS] + [STOP_RUN]


def _set_aside_damaged_results():
    """A result that fails its checksum is moved to <file>.damaged and logged in damage.log
    beside it, an input of the job that reads it: the DAG simulates it again and remakes what
    depends on it (workflow/lib/integrity.py, docs/workflow.md "Faults"). Only in the main
    process, and not in a dry run, which says what a run would do instead."""
    from snakemake.common import Mode
    from snakemake.logging import logger
    from workflow.lib import integrity

    if workflow.mode != Mode.default:
        return
    for path, problem in integrity.damaged(RESULT_FILES).items():
        if getattr(logger, "dryrun", False):
            logger.warning(f"{problem}\n  a run without -n moves it to {path}.damaged and simulates it again")
        else:
            moved = integrity.set_aside(path, problem)
            logger.warning(f"{problem}\n  moved to {moved}: it is simulated again")


_set_aside_damaged_results()


def damage_log(path):
    """[the damage log of a result file] if one was written, else []: an input of the job
    that reads the file, so that a damaged file is remade (workflow/lib/integrity.py)."""
    log = str(Path(path).with_name("damage.log"))
    return [log] if Path(log).exists() else []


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
    """The reduction code: editing it re-reduces (never re-simulates)."""
    return sorted(glob("shearcell_analysis/*.py"))


def figure_helpers():
    """Modules every figure script imports: editing them redraws the figures."""
    return sorted(f for f in glob("figures/_*.py"))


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
