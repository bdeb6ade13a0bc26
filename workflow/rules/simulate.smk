# Stage 2: one kernel run per distinct resolved config.

# writing a config file is not worth a cluster job (--profile workflow/profiles/slurm)
localrules: run_config


rule run_config:
    output:
        "results/runs/{run_id}/config.json",
    params:
        text=run_config_text,
    log:
        "logs/run_config/{run_id}.log",
    resources:
        mem_mb=100,
        runtime=1,
    script:
        "../scripts/write_run_config.py"


rule simulate:
    input:
        kernel=KERNEL_BIN,
        config="results/runs/{run_id}/config.json",
    output:
        "results/runs/{run_id}/run.h5",
    log:
        "logs/simulate/{run_id}.log",
    benchmark:
        "results/benchmarks/simulate/{run_id}.tsv"
    params:
        # not an input: editing how a run is started (or resumed) changes no result
        script="workflow/scripts/simulate.sh",
    threads: run_threads
    resources:
        mem_mb=config["resources"]["simulate_mem_mb"],
        runtime=run_runtime,
    shell:
        # Resumes from the run's checkpoint when it can (simulate.sh). The kernel's progress
        # lines (stderr) are the log; stdout too, in case it says more.
        "bash {params.script} {input.kernel} {input.config} {output} > {log} 2>&1"
