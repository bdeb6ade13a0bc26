# Stage 5: the results page (Snakemake's --report needs CDNs, which this project cannot reach).


rule page:
    input:
        figures=FIGURE_FILES,
        checks="results/checks.md",
        benchmarks=expand("results/benchmarks/simulate/{run_id}.tsv", run_id=RUN_IDS),
        code="workflow/lib/page.py",
        configs=expand("results/runs/{run_id}/config.json", run_id=RUN_IDS),
    output:
        "results/index.md",
    params:
        figures=page_description(),
        studies={name: study_description_of(name) for name in STUDY_NAMES},
        profile=config["profile"],
    log:
        "logs/page.log",
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/make_page.py"
