# Stage 3: reduce each run to NetCDF, then gather each study's runs along its parameter.


rule reduce_run:
    input:
        run="results/runs/{run_id}/run.h5",
        code=analysis_sources(),
        damage=lambda wildcards: damage_log(f"results/runs/{wildcards.run_id}/run.h5"),
    output:
        "results/reduced/{run_id}.nc",
    params:
        reduce=config["reduce"],
        profile=config["profile"],
    log:
        "logs/reduce/{run_id}.log",
    benchmark:
        "results/benchmarks/reduce_run/{run_id}.tsv"
    threads: 1
    resources:
        mem_mb=config["resources"]["reduce_mem_mb"],
        runtime=30,
    script:
        "../scripts/reduce_run.py"


rule make_study:
    input:
        runs=study_reduced,
        code=analysis_sources(),
        damage=study_reduced_damage,
    output:
        "results/studies/{study}.nc",
    params:
        study=study_description,
    log:
        "logs/studies/{study}.log",
    benchmark:
        "results/benchmarks/make_study/{study}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/make_study.py"
