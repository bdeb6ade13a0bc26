"""Expand config/*.yaml into runs (kernel configs keyed by their hash) and study points.

A run's kernel config holds what the workflow config sets (its `kernel` section, the study's
overrides, the schedule) and nothing else: the kernel fills in every other key with its own
default (docs/config.md), so the workflow never restates a kernel default. A run id is the
first 12 hex digits of the sha1 of that config as canonical JSON (sorted keys, numbers as
floats except integer-typed keys), so two study points with equal settings are one run.

A point whose physics (the config less its schedule) equals a named run's (config `runs`) is
served by that named run when the named run's schedule covers the point's (as long, every
snapshot of the point's among its own, contacts if the point needs them): that is how the
6-revolution reference run also stands for mu_bottom = 2e-5 and phi = 0.811. The kernel is
deterministic and its trajectory does not depend on its length or output schedule
(tests/test_schedule_independence.py), so the first revolutions are the short run's.
"""
import copy
import hashlib
import json
from dataclasses import dataclass, field

import jsonschema
import yaml

# Keys that the schedule owns; they do not change the trajectory, only its length and output.
SCHEDULE_PATHS = ("protocol.shear_revolutions", "protocol.shear_time", "output")
# Output keys that change neither the trajectory nor what the run file holds.
NOT_RESULTS = ("progress_interval", "checkpoint_interval")


class PlanError(ValueError):
    """A config that cannot be expanded; the message names the study and key."""


@dataclass
class Point:
    value: object          # the study parameter's value, None for a single-run study
    run_id: str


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
        return [p.run_id for p in self.studies[study].points]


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
    return hashlib.sha1(canonical_json(cfg).encode()).hexdigest()[:12]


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
    runs, run_schedule = {}, {}
    named = {}   # named run -> (physics, id, schedule name)
    for name, spec in config["runs"].items():
        cfg = res.kernel_config(f"runs.{name}", list(spec.get("set", {}).items()), spec["schedule"])
        rid = run_id(cfg)
        runs[rid], run_schedule[rid] = cfg, spec["schedule"]
        named[name] = (physics(cfg), rid, spec["schedule"])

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
            rid = _served_by(cfg, schedule, named, s["from"], config["schedules"], runs)
            if rid is None:
                rid = run_id(cfg)
                runs[rid], run_schedule[rid] = cfg, schedule
            if any(p.run_id == rid for p in study.points) and par:
                raise PlanError(f"{where}: same run as another value of the study")
            study.points.append(Point(v, rid))
        studies[sname] = study
        for f in study.figures:
            figures.setdefault(int(f), []).append(sname)
    # a run no study uses (a named run only) is not simulated
    used = {p.run_id for st in studies.values() for p in st.points}
    runs = {k: v for k, v in runs.items() if k in used}
    run_schedule = {k: v for k, v in run_schedule.items() if k in used}
    return Plan(runs, run_schedule, studies, figures)


def _served_by(cfg, schedule, named, own, schedules, runs):
    """The id of a named run (the study's own first) with the point's physics whose schedule
    covers the point's, or None: the point is then a run of its own."""
    phys = physics(cfg)
    for rname in [own] + [n for n in named if n != own]:
        nphys, rid, nsched = named[rname]
        if (nphys == phys and output_extras(runs[rid]) == output_extras(cfg)
                and schedule_covers(schedules[nsched], schedules[schedule])):
            return rid
    return None


def load_yaml(path):
    with open(path) as fh:
        return yaml.safe_load(fh)
