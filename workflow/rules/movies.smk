# Looking at runs: a movie per run named in config `movies` (target `movies`), and an XDMF
# sidecar beside every run file so that ParaView opens it (target `viewers`; part of `all`).
# docs/viewing.md says what they show and how they are made.

MOVIE_SCRIPTS = ["workflow/scripts/movie.py", "workflow/scripts/run_frames.py"]
XDMF_SCRIPTS = ["workflow/scripts/xdmf.py", "workflow/scripts/run_frames.py"]


def _movie_run_id(entry):
    """Run id of a movies.runs entry: a single-run study (reference) or study=value (mu=0.05)."""
    study, _, value = entry.partition("=")
    if study not in PLAN.studies:
        raise WorkflowError(f"config: movies.runs: '{entry}': no study '{study}' (studies: {STUDY_NAMES})")
    points = PLAN.studies[study].points
    if not value:
        if len(points) != 1:
            values = [p.value for p in points]
            raise WorkflowError(f"config: movies.runs: '{entry}': study '{study}' has {len(points)} runs; "
                                f"name one as {study}=VALUE (values: {values})")
        return points[0].run_id
    try:
        wanted = float(value)
    except ValueError:
        raise WorkflowError(f"config: movies.runs: '{entry}': '{value}' is not a number") from None
    for p in points:
        if p.value is not None and float(p.value) == wanted:
            return p.run_id
    raise WorkflowError(f"config: movies.runs: '{entry}': study '{study}' has no value {value} "
                        f"(values: {[p.value for p in points]})")


def _movies():
    """Movie name -> (run id, options); an entry's own keys override the movies defaults."""
    defaults = {k: v for k, v in config["movies"].items() if k != "runs"}
    out = {}
    for item in config["movies"]["runs"]:
        spec = {"run": item} if isinstance(item, str) else {k: v for k, v in item.items() if v is not None}
        name = spec.pop("name", None) or spec["run"].replace("=", "-")
        rid = _movie_run_id(spec.pop("run"))
        if name in out:
            raise WorkflowError(f"config: movies.runs: two movies named '{name}'")
        out[name] = (rid, {**defaults, **spec})
    return out


MOVIES = _movies()
MOVIE_FILES = expand("results/movies/{movie}.mp4", movie=sorted(MOVIES))
VIEWER_FILES = expand("results/runs/{run_id}/run.{ext}", run_id=RUN_IDS, ext=["xdmf", "xdmf2"])


def movie_args(wildcards):
    rid, o = MOVIES[wildcards.movie]
    args = [f"--field {o['field']}", f"--every {o['every']}", f"--fps {o['fps']}", f"--size {o['size']}",
            f"--crf {o['crf']}", f"--title '{wildcards.movie} (run {rid})'"]
    if o["chains"]:
        args.append("--chains")
    for key in ("start", "end", "max_frames", "vmin", "vmax"):
        if o.get(key) is not None:
            args.append(f"--{key.replace('_', '-')} {o[key]}")
    return " ".join(args)


rule movie:
    input:
        run=lambda wildcards: f"results/runs/{MOVIES[wildcards.movie][0]}/run.h5",
        code=MOVIE_SCRIPTS,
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
    output:
        xdmf3="results/{path}/run.xdmf",
        xdmf2="results/{path}/run.xdmf2",
    params:
        python=PYTHON,
    log:
        "logs/xdmf/{path}.log",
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
