# Stage 4: one script per paper figure, reading study NetCDF files only.


rule figure:
    input:
        unpack(figure_studies),
        script=figure_script,
        helpers=figure_helpers(),
        damage=figure_damage,
    output:
        pdf="results/figures/fig{n}.pdf",
        png="results/figures/fig{n}.png",
    params:
        studies=figure_study_args,
        options=lambda wildcards: json.dumps(config["figures"]),
        python=PYTHON,
        stem=lambda wildcards, output: output.pdf[: -len(".pdf")],
    log:
        "logs/figures/fig{n}.log",
    benchmark:
        "results/benchmarks/figure/fig{n}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "MPLBACKEND=Agg {params.python} {input.script} {params.studies}"
        " --options '{params.options}' --out {params.stem} > {log} 2>&1"
