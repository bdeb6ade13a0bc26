# The jamming scan (docs/jammed.md): the reference cell filled to each geometric phi of
# `readings.jamming.phi`, with friction mu = each of `readings.jamming.mu`, `seeds` seeds per
# point, compressed by the paper's protocol (the `reference` run's kernel config otherwise); the
# mu of `sheared_mu` are sheared through revolution 2. Each run's packing state (contacts per
# disk, load-bearing fraction, ring loads; shearcell_analysis/jamming.py) after compression and
# in every snapshot of revolution 2, and the rule's calibrated reference cell: the smallest phi
# from which every seed stays load-bearing outside the shear zone. Target: `snakemake --cores 2
# jamming` (results/readings/jamming.{json,md,png}).

# The scan's points and configs: readings_plan.smk.

rule jamming_config:
    output:
        "results/readings/jamming/{point}/config.json",
    params:
        text=jamming_config_text,
    log:
        "logs/readings/jamming_config/{point}.log",
    resources:
        mem_mb=100,
        runtime=1,
    script:
        "../scripts/write_run_config.py"


rule jamming_run:
    input:
        kernel=KERNEL_BIN,
        config="results/readings/jamming/{point}/config.json",
    output:
        "results/readings/jamming/{point}/run.h5",
    log:
        "logs/readings/jamming_run/{point}.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=60,
    shell:
        "{input.kernel} run {input.config} -o {output} > {log} 2>&1"


rule jamming:
    input:
        runs=expand("results/readings/jamming/{point}/run.h5", point=JAMMING_POINTS),
        code=analysis_sources(),
        damage=damage_logs(JAMMING_RUNS),
    output:
        json="results/readings/jamming.json",
        md="results/readings/jamming.md",
        png="results/readings/jamming.png",
    params:
        scan=JAMMING,
        literal_fill=jamming_literal_fill(),
    log:
        "logs/readings/jamming.log",
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/jamming_scan.py"


# The candidate preparations of Table II's 2911 disks (docs/jammed.md): the reference run with
# each candidate's kernel keys (a preparation a 1999 code could have used), `seeds` seeds, sheared
# and measured as the jamming scan; target `snakemake --cores 2 preparations`
# (results/readings/preparations.{json,md}).
rule preparation_config:
    output:
        "results/readings/preparations/{point}/config.json",
    params:
        text=preparation_config_text,
    log:
        "logs/readings/preparation_config/{point}.log",
    resources:
        mem_mb=100,
        runtime=1,
    script:
        "../scripts/write_run_config.py"


rule preparation_run:
    input:
        kernel=KERNEL_BIN,
        config="results/readings/preparations/{point}/config.json",
    output:
        "results/readings/preparations/{point}/run.h5",
    log:
        "logs/readings/preparation_run/{point}.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=90,
    shell:
        "{input.kernel} run {input.config} -o {output} > {log} 2>&1"


rule preparations:
    input:
        runs=expand("results/readings/preparations/{point}/run.h5", point=PREPARATION_POINTS),
        code=analysis_sources(),
        damage=damage_logs(PREPARATION_RUNS),
    output:
        json="results/readings/preparations.json",
        md="results/readings/preparations.md",
    params:
        scan=JAMMING,
        candidates=PREPARATIONS["candidates"],
    log:
        "logs/readings/preparations.log",
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/preparations.py"
