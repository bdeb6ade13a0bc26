# The movies and viewer files the config asks for (functions only: the rules are in movies.smk).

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
