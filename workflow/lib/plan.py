"""Expand config/*.yaml into runs (kernel configs keyed by their hash) and study points.

A run's kernel config holds what the workflow config sets (its `kernel` section, the study's
overrides, the schedule, the seed) and nothing else: the kernel fills in every other key with
its own default (docs/config.md), so the workflow never restates a kernel default. A
top-level `preset` (fast, paper, converged: workflow/lib/presets.py, docs/accuracy.md) fills
its numerics keys into every run where the config does not set them.

Each study point is an ensemble of seeds: `seeds: N` on a study (default: the config's
`seeds`) makes N runs whose kernel `seed` is the resolved config's seed + `seed_offset` + k,
k = 0 … N − 1, so a second full run with another `seed_offset` draws another seed set.

A run id is `<hash>-s<seed>`: the first 12 hex digits of the sha1 of the run's kernel config
less its seed, as canonical JSON (sorted keys, numbers as floats except integer-typed keys),
then the seed; so two study points with equal parameters are one run, and the seeds of one
point share the hash. A point's seed whose physics (the config less its schedule) equals a
named run's (config `runs`) with the same seed is served by that named run when the named
run's schedule covers the point's (as long, every snapshot of the point's among its own,
contacts if the point needs them): that is how the 6-revolution reference run also stands for
mu_bottom = 2e-5 and phi = 0.811. The kernel is deterministic and its trajectory does not
depend on its length or output schedule (tests/test_schedule_independence.py). Only a named
run's seed that some study needs as such serves others: a point with more seeds than the
reference study has its remaining seeds as runs of its own schedule.
"""
import copy
import hashlib
import json
from dataclasses import dataclass, field

import jsonschema
import yaml

from workflow.lib.presets import PresetError, apply_preset

# Keys that the schedule owns; they do not change the trajectory, only its length and output.
SCHEDULE_PATHS = ("protocol.shear_revolutions", "protocol.shear_time", "output")
# Output keys that change neither the trajectory nor what the run file holds.
NOT_RESULTS = ("progress_interval", "checkpoint_interval")


class PlanError(ValueError):
    """A config that cannot be expanded; the message names the study and key."""


@dataclass
class Point:
    value: object          # the study parameter's value, None for a single-run study
    run_ids: list          # one run per seed
    seeds: list            # the kernel seed of each run

    @property
    def run_id(self):
        """The first seed's run."""
        return self.run_ids[0]


@dataclass
class Study:
    name: str
    figures: list
    parameter: dict        # None for a single-run study
    description: str
    points: list = field(default_factory=list)


@dataclass
class Plan:
    runs: dict             # run id -> kernel config (dict)
    run_schedule: dict     # run id -> schedule name
    studies: dict          # study name -> Study
    figures: dict          # figure number -> list of study names

    def study_runs(self, study):
        """Every run of the study, point by point, seed by seed (make_study's input order)."""
        return [rid for p in self.studies[study].points for rid in p.run_ids]


def set_path(cfg, dotted, value):
    """Set cfg[a][b][c] = value for dotted 'a.b.c'; None deletes the key."""
    keys = dotted.split(".")
    node = cfg
    for k in keys[:-1]:
        node = node.setdefault(k, {})
        if not isinstance(node, dict):
            raise PlanError(f"{dotted}: '{k}' is not an object")
    if value is None:
        node.pop(keys[-1], None)
    else:
        node[keys[-1]] = value


def drop_nulls(obj):
    if isinstance(obj, dict):
        return {k: drop_nulls(v) for k, v in obj.items() if v is not None}
    if isinstance(obj, list):
        return [drop_nulls(v) for v in obj]
    return obj


def integer_keys(schema):
    """Names of the kernel keys typed integer, the only numbers kept as int in a run's JSON."""
    found = set()

    def walk(node):
        if isinstance(node, dict):
            for name, sub in node.get("properties", {}).items():
                kind = sub.get("type") if isinstance(sub, dict) else None
                if kind == "integer" or (isinstance(kind, list) and "integer" in kind):
                    found.add(name)
            for v in node.values():
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)

    walk(schema)
    return found


def normalise_numbers(obj, ints, key=None):
    """1 and 1.0 must hash alike: every number becomes a float except integer-typed keys."""
    if isinstance(obj, dict):
        return {k: normalise_numbers(v, ints, k) for k, v in obj.items()}
    if isinstance(obj, list):
        return [normalise_numbers(v, ints, key) for v in obj]
    if isinstance(obj, bool) or not isinstance(obj, (int, float)):
        return obj
    return int(obj) if key in ints else float(obj)


def canonical_json(cfg):
    return json.dumps(cfg, sort_keys=True, separators=(",", ":"), ensure_ascii=True)


def run_id(cfg):
    """`<hash>-s<seed>`: the hash of the config less its seed, then the seed (contract 5)."""
    rest = {k: v for k, v in cfg.items() if k != "seed"}
    h = hashlib.sha1(canonical_json(rest).encode()).hexdigest()[:12]
    return f"{h}-s{cfg.get('seed', DEFAULT_SEED)}"


# the kernel's default seed (kernel.schema.yaml), for a config that does not set one
DEFAULT_SEED = 1


def with_seed(cfg, seed):
    out = copy.deepcopy(cfg)
    out["seed"] = int(seed)
    return out


def physics(cfg):
    out = copy.deepcopy(cfg)
    for dotted in SCHEDULE_PATHS:
        set_path(out, dotted, None)
    return canonical_json(out)


def snapshot_times(snapshots):
    """The snapshot grid of a schedule: (start, interval, count)."""
    return float(snapshots["start"]), float(snapshots["interval"]), int(snapshots["count"])


def _on_grid(x, start, interval):
    q = (x - start) / interval
    return q >= -1e-9 and abs(q - round(q)) < 1e-6


def schedule_covers(long, short):
    """True when a run on schedule `long` holds everything a run on `short` would: at least as
    many revolutions, contacts if `short` writes them, and every snapshot of `short` (the same
    times, on `long`'s grid)."""
    if float(long["shear_revolutions"]) < float(short["shear_revolutions"]) - 1e-12:
        return False
    if short["contacts"] and not long["contacts"]:
        return False
    ls, li, ln = snapshot_times(long["snapshots"])
    ss, si, sn = snapshot_times(short["snapshots"])
    if sn == 0:
        return True
    last_short, last_long = ss + si * (sn - 1), ls + li * (ln - 1)
    return (ln > 0 and _on_grid(ss, ls, li) and (sn == 1 or _on_grid(si, 0.0, li))
            and last_short <= last_long + 1e-9 * max(1.0, abs(last_long)))


def output_extras(cfg):
    """The output keys a run sets besides its schedule's that change what its file holds."""
    out = cfg.get("output", {})
    return {k: v for k, v in out.items() if k not in ("snapshots", "contacts") + NOT_RESULTS}


def apply_schedule(cfg, schedule):
    set_path(cfg, "protocol.shear_time", None)
    set_path(cfg, "protocol.shear_revolutions", schedule["shear_revolutions"])
    set_path(cfg, "output.snapshots", dict(schedule["snapshots"]))
    set_path(cfg, "output.contacts", bool(schedule["contacts"]))


class _Resolver:
    def __init__(self, config, kernel_schema):
        self.config = config
        self.schema = kernel_schema
        self.ints = integer_keys(kernel_schema)
        self.validator = jsonschema.Draft7Validator(kernel_schema)

    def kernel_config(self, where, overrides, schedule_name):
        cfg = copy.deepcopy(self.config["kernel"])
        for dotted, value in overrides:
            set_path(cfg, dotted, value)
        try:
            apply_preset(cfg, self.config.get("preset"), set_path)
        except PresetError as err:
            raise PlanError(str(err)) from None
        schedules = self.config["schedules"]
        if schedule_name not in schedules:
            raise PlanError(f"{where}: schedule '{schedule_name}' is not in schedules ({sorted(schedules)})")
        apply_schedule(cfg, schedules[schedule_name])
        cfg = normalise_numbers(drop_nulls(cfg), self.ints)
        errors = sorted(self.validator.iter_errors(cfg), key=lambda e: list(e.path))
        if errors:
            e = errors[0]
            path = ".".join(str(p) for p in e.path) or "(top level)"
            raise PlanError(f"{where}: kernel config invalid at {path}: {e.message}")
        return cfg


def validated(config, schema_path):
    """Validate a merged workflow config against workflow/schemas/config.schema.yaml, filling the
    workflow's own defaults, and return (config, written): the `kernel` section stays as the
    config files wrote it (the schema's kernel defaults are not copied in: the kernel fills
    those), `written` is the studies as written, before any default. The Snakefile and the
    tests both call this."""
    from snakemake.utils import validate

    written = {"kernel": copy.deepcopy(config.get("kernel", {})),
               "studies": copy.deepcopy(config.get("studies", {}))}
    validate(config, str(schema_path))
    config["kernel"] = written["kernel"]
    return config, written


def check_studies(config, written):
    """A study must be complete as written: a name that only an overlay config mentions (a
    misspelling of a study of config/paper.yaml) would otherwise become a study of its own,
    quietly, with the schema's defaults. Every study names its figures ([] for one only the
    checks read)."""
    for name in config["studies"]:
        if "figures" not in (written["studies"].get(name) or {}):
            raise PlanError(f"studies.{name}: unknown study (it names no `figures`; the studies are "
                            f"{sorted(n for n in config['studies'] if n != name)}); a new study must "
                            "name its figures, [] for one that only the checks read")


def build_plan(config, kernel_schema, written=None):
    """Expand a validated workflow config into a Plan (written: see `validated`)."""
    if written is not None:
        check_studies(config, written)
    res = _Resolver(config, kernel_schema)
    default_seeds = int(config.get("seeds", 1))
    offset = int(config.get("seed_offset", 0))

    # the named runs, without their seeds
    named = {}   # named run -> (config, schedule)
    for name, spec in config["runs"].items():
        cfg = res.kernel_config(f"runs.{name}", list(spec.get("set", {}).items()), spec["schedule"])
        named[name] = (cfg, spec["schedule"])

    # every study point and seed as its own config
    requests = []   # (study, Study, value, [(cfg, schedule)], from)
    studies, figures = {}, {}
    for sname, s in config["studies"].items():
        if s["from"] not in config["runs"]:
            raise PlanError(f"studies.{sname}.from: '{s['from']}' is not in runs ({sorted(config['runs'])})")
        base = config["runs"][s["from"]]
        schedule = s.get("schedule") or base["schedule"]
        common = list(base.get("set", {}).items()) + list(s.get("set", {}).items())
        par = s.get("parameter") or None
        if par and not par.get("values"):
            par = None      # no values: a single-run study
        values = par["values"] if par else [None]
        if par and not par["keys"]:
            raise PlanError(f"studies.{sname}.parameter.keys: empty")
        n_seeds = int(s.get("seeds") or default_seeds)
        study = Study(sname, list(s["figures"]), par, s.get("description", ""))
        for v in values:
            overrides = list(common)
            if par:
                overrides += [(k, v) for k in par["keys"]]
                for case in par.get("cases", []):
                    if float(case["value"]) == float(v):
                        overrides += list(case.get("set", {}).items())
            where = f"studies.{sname}" + (f" ({par['name']} = {v})" if par else "")
            cfg = res.kernel_config(where, overrides, schedule)
            first = int(cfg.get("seed", DEFAULT_SEED)) + offset
            seeded = [with_seed(cfg, first + k) for k in range(n_seeds)]
            requests.append((study, v, where, seeded, schedule, s["from"]))
        studies[sname] = study
        for f in study.figures:
            figures.setdefault(int(f), []).append(sname)

    # a named run's seed serves other points only where some study asks for it as it is
    wanted = {run_id(c) for *_, seeded, _, _ in requests for c in seeded}
    serving = {}   # (named run, physics) -> (id, config, schedule)
    for name, (cfg, sched) in named.items():
        for *_, seeded, _, _ in requests:
            for c in seeded:
                nc = with_seed(cfg, c["seed"])
                if run_id(nc) in wanted:
                    serving[(name, physics(nc))] = (run_id(nc), nc, sched)

    runs, run_schedule = {}, {}
    for study, v, where, seeded, schedule, origin in requests:
        ids, seeds = [], []
        for c in seeded:
            # the study's own named run first, then any other with the same physics
            for rname in [origin] + [n for n in named if n != origin]:
                hit = serving.get((rname, physics(c)))
                if hit and _covers(hit, c, schedule, config["schedules"]):
                    rid, rc, rs = hit
                    break
            else:
                rid, rc, rs = run_id(c), c, schedule
            runs[rid], run_schedule[rid] = rc, rs
            ids.append(rid)
            seeds.append(c["seed"])
        if study.parameter and any(set(ids) & set(p.run_ids) for p in study.points):
            raise PlanError(f"{where}: same run as another value of the study")
        study.points.append(Point(v, ids, seeds))
    return Plan(runs, run_schedule, studies, figures)


def _covers(hit, cfg, schedule, schedules):
    """A named run serves a point's seed only if its schedule covers the point's and it writes
    the same extra output: else a long point would get a short run without contacts."""
    _, rc, rs = hit
    return output_extras(rc) == output_extras(cfg) and schedule_covers(schedules[rs], schedules[schedule])


def load_yaml(path):
    with open(path) as fh:
        return yaml.safe_load(fh)
