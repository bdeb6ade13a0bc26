# Stage 6: what this results tree measured, in one file, results/numbers.json
# (workflow/lib/numbers.py): the checks and claims, the seed stability of the verdicts, the main
# job's wall and CPU time and the kernel's share, and the LAMMPS race and the speed/accuracy
# sweep where they are in the tree. The book's generated pages come from a committed copy of
# it (docs/data/numbers.json; python3 -m workflow.lib.book publish results/numbers.json).
from workflow.lib.numbers import optional_inputs


rule stability:
    # How often two independent runs at this run's seed counts would judge each check
    # differently (paper_checks/stability.py; docs/statistics.md).
    input:
        checks="results/checks.json",
        code=CHECKS_SOURCES,
    output:
        json="results/stability.json",
        md="results/stability.md",
    log:
        "logs/stability.log",
    benchmark:
        "results/benchmarks/stability/stability.tsv"
    params:
        python=PYTHON,
    threads: 1
    resources:
        mem_mb=1000,
        runtime=30,
    shell:
        "{params.python} -m paper_checks.stability --results results --json {output.json}.partial"
        " --md {output.md}.partial > {log} 2>&1"
        " && mv {output.json}.partial {output.json} && mv {output.md}.partial {output.md}"


rule numbers:
    # After every job whose time it reads: the figures wait for the simulations and reductions,
    # the sidecars for the runs. Not after the page, so that editing the page reruns only it.
    input:
        checks="results/checks.json",
        stability="results/stability.json",
        figure_files=FIGURE_FILES,
        viewers=VIEWER_FILES,
        figures=list(FIGURE_SCRIPTS.values()),
        code=["workflow/lib/numbers.py", "workflow/lib/runlog.py"],
        measured=optional_inputs(),
    output:
        "results/numbers.json",
    params:
        figures={f"{n:02d}": {"script": FIGURE_SCRIPTS[n], "studies": PLAN.figures[n]} for n in FIGURES},
        profile=config["profile"],
        config_files=[str(f) for f in workflow.configfiles],
        # --cores as given (None under --cluster without it): the cores the wall time was on
        cores=lambda wildcards: getattr(workflow, "_cores", None),
    log:
        "logs/numbers.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/make_numbers.py"
