# Planning (config -> runs and study points) and the input functions of every rule.
import json
import sys
from glob import glob
from pathlib import Path

sys.path.insert(0, str(Path(workflow.basedir).parent))
from workflow.lib.plan import PlanError, build_plan, load_yaml  # noqa: E402

KERNEL_BIN = config["kernel_bin"]
KERNEL_SCHEMA = load_yaml(str(Path(workflow.basedir) / "schemas" / "kernel.schema.yaml"))
try:
    PLAN = build_plan(config, KERNEL_SCHEMA)
except PlanError as err:
    raise WorkflowError(f"config: {err}") from None

RUN_IDS = sorted(PLAN.runs)
STUDY_NAMES = sorted(PLAN.studies)


def _figure_scripts():
    scripts = {}
    for path in sorted(glob("figures/fig[0-9][0-9]_*.py")):
        scripts[int(Path(path).name[3:5])] = path
    return scripts


FIGURE_SCRIPTS = _figure_scripts()
_missing = sorted(set(PLAN.figures) - set(FIGURE_SCRIPTS))
if _missing:
    raise WorkflowError(f"config: studies name figures without a script in figures/: {_missing}")
FIGURES = sorted(PLAN.figures)
FIGURE_FILES = expand("results/figures/fig{n:02d}.{ext}", n=FIGURES, ext=["pdf", "png"])


def kernel_sources():
    """The build's inputs: a kernel edit rebuilds it (and, by mtime, reruns the simulations)."""
    files = [f for f in glob("kernel/**/*", recursive=True) if Path(f).is_file()]
    return sorted(files) + [f for f in ["CMakeLists.txt"] if Path(f).exists()]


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
        "run_ids": [p.run_id for p in s.points],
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
