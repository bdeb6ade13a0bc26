# The speed/accuracy trade of the kernel's numerics (docs/accuracy.md): `snakemake --cores all
# tradeoff`. Its own config, config/tradeoff.yaml (`tradeoff_config`), sweeps the integrators
# and t_c/dt (and, at the baseline, skin and near_skin) over (a) head-on collisions and an
# elastic gas and (b) the reference cell of the workflow config; a refused (exit 2) or unstable
# (exit 3) point is a result of the sweep, recorded in its JSON, not a failed job.
# The sweep's points: tradeoff_plan.smk.

wildcard_constraints:
    point="[A-Za-z0-9_.-]+",


rule tradeoff_collision:
    input:
        kernel=KERNEL_BIN,
        code=TRADEOFF_CODE["twobody"],
    output:
        f"{TRADEOFF_OUT}/collision/{{point}}.json",
    params:
        python=PYTHON,
        cases=lambda w: json.dumps(TRADEOFF["collision"], sort_keys=True),
        integrator=lambda w: w.point.split("-")[0],
        ratio=lambda w: w.point.split("-")[1],
    log:
        "logs/tradeoff/collision/{point}.log",
    threads: 1
    resources:
        mem_mb=300,
        runtime=5,
    shell:
        "{params.python} workflow/scripts/tradeoff_twobody.py collision --kernel {input.kernel}"
        " --integrator {params.integrator} --tc-over-dt {params.ratio} --cases '{params.cases}'"
        " --work {output}.work --out {output} > {log} 2>&1"


rule tradeoff_gas:
    input:
        kernel=KERNEL_BIN,
        code=TRADEOFF_CODE["twobody"],
    output:
        f"{TRADEOFF_OUT}/gas/{{point}}.json",
    params:
        python=PYTHON,
        args=lambda w: tradeoff_gas_args(tradeoff_point("gas", w)),
    log:
        "logs/tradeoff/gas/{point}.log",
    threads: 1
    resources:
        mem_mb=300,
        runtime=10,
    shell:
        "{params.python} workflow/scripts/tradeoff_twobody.py gas --kernel {input.kernel} {params.args}"
        " --work {output}.work --out {output} > {log} 2>&1"


rule tradeoff_cell_config:
    output:
        f"{TRADEOFF_OUT}/cell/{{point}}/config.json",
    params:
        text=lambda w: json.dumps(tradeoff_point("cell", w).kernel, indent=2, sort_keys=True),
    log:
        "logs/tradeoff/cell/{point}.config.log",
    resources:
        mem_mb=100,
        runtime=1,
    script:
        "../scripts/write_run_config.py"


rule tradeoff_cell:
    # One kernel run of the reference cell (minutes), reduced and its paper-check quantities
    # evaluated; status.json says whether it ran, was refused or went unstable.
    input:
        kernel=KERNEL_BIN,
        config=f"{TRADEOFF_OUT}/cell/{{point}}/config.json",
        code=TRADEOFF_CODE["cell"] + analysis_sources(),
    output:
        f"{TRADEOFF_OUT}/cell/{{point}}/status.json",
    params:
        python=PYTHON,
        reduce=lambda w: json.dumps(tradeoff_plan.reduce_settings(TRADEOFF, config), sort_keys=True),
        keep="--keep-run" if TRADEOFF["cell"].get("keep_runs") else "",
    log:
        "logs/tradeoff/cell/{point}.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=60,
    shell:
        "{params.python} workflow/scripts/tradeoff_cell.py --kernel {input.kernel} --config {input.config}"
        " --reduce '{params.reduce}' --out {output} {params.keep} > {log} 2>&1"


rule tradeoff_collect:
    input:
        collision=expand(f"{TRADEOFF_OUT}/collision/{{p}}.json", p=TRADEOFF_COLLISIONS),
        gas=expand(f"{TRADEOFF_OUT}/gas/{{p}}.json", p=sorted(TRADEOFF_GAS)),
        cell=expand(f"{TRADEOFF_OUT}/cell/{{p}}/status.json", p=sorted(TRADEOFF_CELL)),
        code=TRADEOFF_CODE["collect"],
        tradeoff_config=config["tradeoff_config"],
    output:
        json=f"{TRADEOFF_OUT}/tradeoff.json",
        md=f"{TRADEOFF_OUT}/tradeoff.md",
    params:
        python=PYTHON,
    log:
        "logs/tradeoff/collect.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "{params.python} workflow/scripts/tradeoff_collect.py --config {input.tradeoff_config}"
        " --results $(dirname {output.json}) --json {output.json} --md {output.md} > {log} 2>&1"


rule tradeoff_figure:
    input:
        json=f"{TRADEOFF_OUT}/tradeoff.json",
        code=TRADEOFF_CODE["figure"],
    output:
        png=f"{TRADEOFF_OUT}/tradeoff.png",
        pdf=f"{TRADEOFF_OUT}/tradeoff.pdf",
    params:
        python=PYTHON,
    log:
        "logs/tradeoff/figure.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    shell:
        "{params.python} workflow/scripts/tradeoff_figure.py {input.json} {output.png} {output.pdf} > {log} 2>&1"


rule tradeoff:
    input:
        f"{TRADEOFF_OUT}/tradeoff.json",
        f"{TRADEOFF_OUT}/tradeoff.md",
        f"{TRADEOFF_OUT}/tradeoff.png",
