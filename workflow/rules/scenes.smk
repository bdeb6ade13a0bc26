# Runs of the kernel's scenes other than the paper's cell. The cooling scene (docs/model.md): the
# gas of `scenes.cooling.config`, `scenes.cooling.seeds` seeds, its mean kinetic energy against
# Haff's law. Target: `snakemake --cores 2 cooling` (results/scenes/cooling.{json,md,png}).


# The runs and their configs: scenes_plan.smk.

rule cooling_config:
    input:
        COOLING["config"],
    output:
        "results/scenes/cooling/s{seed}/config.json",
    params:
        text=cooling_config_text,
    log:
        "logs/scenes/cooling_config/s{seed}.log",
    resources:
        mem_mb=100,
        runtime=1,
    script:
        "../scripts/write_run_config.py"


rule cooling_run:
    input:
        kernel=KERNEL_BIN,
        config="results/scenes/cooling/s{seed}/config.json",
    output:
        "results/scenes/cooling/s{seed}/run.h5",
    log:
        "logs/scenes/cooling_run/s{seed}.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=30,
    shell:
        "{input.kernel} run {input.config} -o {output} > {log} 2>&1"


rule cooling:
    input:
        runs=COOLING_RUNS,
        code=analysis_sources(),
        damage=damage_logs(COOLING_RUNS),
    output:
        json="results/scenes/cooling.json",
        md="results/scenes/cooling.md",
        png="results/scenes/cooling.png",
    log:
        "logs/scenes/cooling.log",
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/cooling_haff.py"
