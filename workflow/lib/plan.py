"""Expand config/*.yaml into runs (kernel configs keyed by their hash) and study points.

A run id is the first 12 hex digits of the sha1 of the run's kernel config as canonical JSON,
so two study points with equal parameters are one run. A point whose physics (the config less
its schedule) equals a named run's (config `runs`) is served by that named run, which is how
the 6-revolution reference run also stands for mu_bottom = 2e-5 and phi = 0.811: the kernel is
deterministic, so its first revolutions are the short run's trajectory.
"""
import copy
import hashlib
import json
from dataclasses import dataclass, field

import jsonschema
import yaml

# Keys that the schedule owns; they do not change the trajectory, only its length and output.
SCHEDULE_PATHS = ("protocol.shear_revolutions", "protocol.shear_time", "output")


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
                if isinstance(sub, dict) and sub.get("type") == "integer":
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


def build_plan(config, kernel_schema):
    """Expand a validated workflow config into a Plan."""
    res = _Resolver(config, kernel_schema)
    runs, run_schedule = {}, {}
    named = {}   # named run -> (physics, id)
    for name, spec in config["runs"].items():
        cfg = res.kernel_config(f"runs.{name}", list(spec.get("set", {}).items()), spec["schedule"])
        rid = run_id(cfg)
        runs[rid], run_schedule[rid] = cfg, spec["schedule"]
        named[name] = (physics(cfg), rid)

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
            rid = run_id(cfg)
            # the study's own named run first, then any other with the same physics
            for rname in [s["from"]] + [n for n in named if n != s["from"]]:
                if named[rname][0] == physics(cfg):
                    rid = named[rname][1]
                    break
            else:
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


def load_yaml(path):
    with open(path) as fh:
        return yaml.safe_load(fh)
