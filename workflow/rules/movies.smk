# Looking at runs: a movie per run named in config `movies` (target `movies`), and an XDMF
# sidecar beside every run file so that ParaView opens it (target `viewers`; part of `all`).
# docs/viewing.md says what they show and how they are made.

# The movie names, their runs and options: movies_plan.smk.

# writing a sidecar takes milliseconds: never worth a cluster job
localrules: xdmf


rule movie:
    input:
        run=lambda wildcards: f"results/runs/{MOVIES[wildcards.movie][0]}/run.h5",
        code=MOVIE_SCRIPTS,
        damage=lambda wildcards: damage_log(f"results/runs/{MOVIES[wildcards.movie][0]}/run.h5"),
    output:
        "results/movies/{movie}.mp4",
    params:
        args=movie_args,
        python=PYTHON,
    log:
        "logs/movies/{movie}.log",
    wildcard_constraints:
        movie=r"[A-Za-z0-9_.+-]+",
    threads: 1
    resources:
        mem_mb=1500,
        runtime=lambda wildcards: config["movies"]["runtime_min"],
    shell:
        "MPLBACKEND=Agg {params.python} workflow/scripts/movie.py {input.run} {output} {params.args} > {log} 2>&1"


rule movies:
    input:
        MOVIE_FILES,


rule xdmf:
    # No data is copied: both files point into run.h5 (docs/viewing.md).
    input:
        run="results/{path}/run.h5",
        code=XDMF_SCRIPTS,
        damage=lambda wildcards: damage_log(f"results/{wildcards.path}/run.h5"),
    output:
        xdmf3="results/{path}/run.xdmf",
        xdmf2="results/{path}/run.xdmf2",
    params:
        python=PYTHON,
    log:
        "logs/xdmf/{path}.log",
    benchmark:
        "results/benchmarks/xdmf/{path}.tsv"
    wildcard_constraints:
        path=r"runs/[0-9a-f]{12}-s[0-9]+|checks/[a-z_]+",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "{params.python} workflow/scripts/xdmf.py {input.run} > {log} 2>&1"


rule viewers:
    input:
        VIEWER_FILES,
