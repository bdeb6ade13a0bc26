# Stage 5: the paper's claims (paper_checks/claims.yaml) judged against results/ -> checks.{json,md}.
# The checker reads every study the config defines; a study a config leaves out (the smoke
# config) makes its claims NOT COMPUTABLE rather than breaking the DAG.
# The checker's code, claims and data are inputs: editing a claim or a tolerance reruns the
# checks (its READMEs do not). Every output is written under a temporary name and renamed.
CHECKS_SOURCES = sorted(f for f in glob("paper_checks/**/*", recursive=True)
                        if Path(f).is_file() and "__pycache__" not in f and not f.endswith(".md"))


# a one-line config: not worth a cluster job (--profile workflow/profiles/slurm)
localrules: checks_stop_config


rule checks_stop_config:
    input:
        code="paper_checks/stop_scene.py",
    output:
        "results/checks/bottom_stop/config.json",
    log:
        "logs/checks/stop_config.log",
    params:
        python=PYTHON,
    resources:
        mem_mb=100,
        runtime=1,
    shell:
        "{params.python} -m paper_checks.stop_scene {output}.partial > {log} 2>&1"
        " && mv {output}.partial {output}"


rule checks_stop_run:
    # Claim 2: one disk, mu_bottom = 2e-5, stops in v0 / (mu g). About a second of kernel time.
    input:
        kernel=KERNEL_BIN,
        config="results/checks/bottom_stop/config.json",
    output:
        "results/checks/bottom_stop/run.h5",
    log:
        "logs/checks/stop_run.log",
    benchmark:
        "results/benchmarks/checks_stop_run/bottom_stop.tsv"
    threads: 1
    resources:
        mem_mb=200,
        runtime=5,
    shell:
        "{input.kernel} run {input.config} -o {output} > {log} 2>&1"


rule checks:
    input:
        studies=expand("results/studies/{study}.nc", study=STUDY_NAMES),
        stop_run=STOP_RUN,
        code=CHECKS_SOURCES,
        damage=damage_logs([STOP_RUN] + [f"results/studies/{s}.nc" for s in STUDY_NAMES]),
    output:
        json="results/checks.json",
        md="results/checks.md",
    log:
        "logs/checks.log",
    benchmark:
        "results/benchmarks/checks/checks.tsv"
    params:
        python=PYTHON,
    threads: 1
    # every check judged again under each alternative of its chosen freedoms (docs/checks.md):
    # a couple of hundred evaluations, each with its seed jackknife
    resources:
        mem_mb=1000,
        runtime=30,
    shell:
        "{params.python} -m paper_checks --results results --out {output.json}.partial"
        " --md {output.md}.partial > {log} 2>&1"
        " && mv {output.json}.partial {output.json} && mv {output.md}.partial {output.md}"
