# The jamming point of this disk mixture (docs/workflow.md, "Readings of the paper, tested"):
# the reference cell filled to geometric packing fractions `readings.jamming.phi`, with friction
# mu = each of `readings.jamming.mu`, compressed by the paper's protocol (the kernel config of the
# `reference` run otherwise) and measured after relaxation: contacts per disk, the fraction of
# disks that carry load, overlaps, the load on the rings (shearcell_analysis/packing_state.py).
# A packing below jamming has no load-bearing network: the question behind the force tail, the
# far field and phi = 0.834 "blocked". Target: `snakemake --cores 2 jamming` (a minute a point).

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
        runtime=30,
    shell:
        "{input.kernel} run {input.config} -o {output} > {log} 2>&1"


rule jamming:
    input:
        runs=expand("results/readings/jamming/{point}/run.h5", point=JAMMING_POINTS),
        code=analysis_sources(),
    output:
        json="results/readings/jamming.json",
        md="results/readings/jamming.md",
    log:
        "logs/readings/jamming.log",
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/jamming_table.py"
