"""Expand config/tradeoff.yaml into the points of the trade-off sweep (docs/accuracy.md).

Three kinds of points, each one job of workflow/rules/tradeoff.smk:
- collision `{integrator}-{ratio}`: head-on collisions (every case of `collision`);
- gas `{integrator}-{ratio}[-skin{x}|-near{f}]`: the elastic gas;
- cell `{integrator}-{ratio}-seed{s}[-skin{x}|-near{f}]`: the reference cell at that setting.
`skip` lists cell points left out (the costly ones that add least, where the sweep must fit a
loaded machine: config/tradeoff_short.yaml); the report says which.
A point's id names its setting; its kernel config is the workflow config's named run
`cell.from` with `cell.set`, the schedule and the numerics applied (validated against the
kernel's schema).
"""
from __future__ import annotations

import copy
import sys
from dataclasses import dataclass, field
from pathlib import Path

import jsonschema

sys.path.insert(0, str(Path(__file__).resolve().parent.parent.parent))
from workflow.lib.plan import drop_nulls, integer_keys, load_yaml, normalise_numbers, set_path  # noqa: E402

SCHEMA = {
    "type": "object",
    "additionalProperties": False,
    "required": ["integrators", "tc_over_dt", "converged", "baseline", "collision", "gas", "cell", "norms"],
    "properties": {
        "name": {"type": "string"},
        "integrators": {"type": "array", "items": {"enum": ["verlet", "gear", "euler"]}, "minItems": 1},
        "tc_over_dt": {"type": "array", "items": {"type": "number", "exclusiveMinimum": 0}, "minItems": 1},
        "converged": {"$ref": "#/definitions/setting"},
        "baseline": {"$ref": "#/definitions/setting"},
        "skin": {"type": "array", "items": {"type": "number", "exclusiveMinimum": 0}},
        "near_skin": {"type": "array", "items": {"type": "number", "exclusiveMinimum": 0, "maximum": 1}},
        "collision": {"type": "object", "minProperties": 1,
                      "additionalProperties": {"type": "object"}},
        "gas": {"type": "object", "additionalProperties": False,
                "required": ["n", "speed", "R", "duration", "seeds"],
                "properties": {"n": {"type": "integer", "minimum": 2}, "speed": {"type": "number"},
                               "R": {"type": "number"}, "duration": {"type": "number"},
                               "seeds": {"type": "array", "items": {"type": "integer"}, "minItems": 1}}},
        "cell": {"type": "object", "additionalProperties": False,
                 "required": ["from", "shear_revolutions", "snapshots", "window", "seeds"],
                 "properties": {"from": {"type": "string"}, "set": {"type": "object"},
                                "shear_revolutions": {"type": "number", "exclusiveMinimum": 0},
                                "snapshots": {"type": "object"}, "contacts": {"type": "boolean"},
                                "window": {"type": "object"},
                                "seeds": {"type": "array", "items": {"type": "integer"}, "minItems": 2},
                                "keep_runs": {"type": "boolean"}}},
        "skip": {"type": "array", "items": {"type": "string"}, "uniqueItems": True},
        "norms": {"type": "object", "additionalProperties": False, "required": ["vt_log", "spin", "phi"],
                  "properties": {k: {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}
                                 for k in ("vt_log", "spin", "phi")}},
    },
    "definitions": {"setting": {"type": "object", "additionalProperties": False,
                                "required": ["integrator", "tc_over_dt"],
                                "properties": {"integrator": {"enum": ["verlet", "gear", "euler"]},
                                               "tc_over_dt": {"type": "number"}}}},
}


class TradeoffError(ValueError):
    pass


def load(path):
    tc = load_yaml(path)
    try:
        jsonschema.validate(tc, SCHEMA)
    except jsonschema.ValidationError as e:
        where = ".".join(str(p) for p in e.absolute_path) or "(top level)"
        raise TradeoffError(f"{path}: {where}: {e.message}") from None
    if tc["converged"]["tc_over_dt"] not in tc["tc_over_dt"] or tc["converged"]["integrator"] not in tc["integrators"]:
        raise TradeoffError(f"{path}: converged must be one of the swept settings")
    return tc


def check_skip(tc, ids):
    """`skip` names cell points of the sweep, never the converged run at the first seed nor the
    baseline (every error and every list variant is measured against them)."""
    skip = set(tc.get("skip", []))
    unknown = sorted(skip - set(ids))
    if unknown:
        raise TradeoffError(f"skip: {unknown} are not cell points of the sweep (e.g. {sorted(ids)[:3]})")
    seeds = tc["cell"]["seeds"]
    keep = [f"{s['integrator']}-{fmt(s['tc_over_dt'])}-seed{seeds[0]}" for s in (tc["converged"], tc["baseline"])]
    keep.append(f"{tc['converged']['integrator']}-{fmt(tc['converged']['tc_over_dt'])}-seed{seeds[1]}")
    if skip & set(keep):
        raise TradeoffError(f"skip: {sorted(skip & set(keep))} cannot be skipped (the reference, the baseline, "
                            "and a second converged seed for the noise floor)")
    return skip


def fmt(x):
    return f"{x:g}"


@dataclass
class Point:
    id: str
    integrator: str
    tc_over_dt: float
    seed: int = 1
    skin: float | None = None        # in species[0].diameter
    near_skin: float | None = None   # fraction of skin
    kernel: dict = field(default_factory=dict)


def settings(tc):
    """(integrator, ratio) of the main sweep."""
    return [(i, r) for i in tc["integrators"] for r in tc["tc_over_dt"]]


def list_variants(tc):
    """Neighbour-list variants at the baseline: (suffix, skin, near_skin)."""
    out = [(f"-skin{fmt(s)}", s, None) for s in tc.get("skin", [])]
    out += [(f"-near{fmt(f)}", None, f) for f in tc.get("near_skin", [])]
    return out


def collision_ids(tc):
    return [f"{i}-{fmt(r)}" for i, r in settings(tc)]


def gas_points(tc):
    pts = [Point(f"{i}-{fmt(r)}", i, r) for i, r in settings(tc)]
    b = tc["baseline"]
    pts += [Point(f"{b['integrator']}-{fmt(b['tc_over_dt'])}{suffix}", b["integrator"], b["tc_over_dt"],
                  skin=s, near_skin=f) for suffix, s, f in list_variants(tc)]
    return {p.id: p for p in pts}


def cell_points(tc, wf_config, kernel_schema):
    seeds = tc["cell"]["seeds"]
    pts = [Point(f"{i}-{fmt(r)}-seed{seeds[0]}", i, r, seeds[0]) for i, r in settings(tc)]
    c = tc["converged"]
    pts += [Point(f"{c['integrator']}-{fmt(c['tc_over_dt'])}-seed{s}", c["integrator"], c["tc_over_dt"], s)
            for s in seeds[1:]]
    b = tc["baseline"]
    pts += [Point(f"{b['integrator']}-{fmt(b['tc_over_dt'])}-seed{seeds[0]}{suffix}", b["integrator"],
                  b["tc_over_dt"], seeds[0], s, f) for suffix, s, f in list_variants(tc)]
    skip = check_skip(tc, [p.id for p in pts])
    pts = [p for p in pts if p.id not in skip]
    ints = integer_keys(kernel_schema)
    validator = jsonschema.Draft7Validator(kernel_schema)
    for p in pts:
        p.kernel = cell_kernel_config(tc, wf_config, p, ints, validator)
    return {p.id: p for p in pts}


def cell_kernel_config(tc, wf_config, p, ints, validator):
    runs = wf_config["runs"]
    cell = tc["cell"]
    if cell["from"] not in runs:
        raise TradeoffError(f"cell.from: '{cell['from']}' is not a run of the workflow config ({sorted(runs)})")
    cfg = copy.deepcopy(wf_config["kernel"])
    for k, v in list(runs[cell["from"]].get("set", {}).items()) + list(cell.get("set", {}).items()):
        set_path(cfg, k, v)
    set_path(cfg, "seed", p.seed)
    set_path(cfg, "protocol.shear_time", None)
    set_path(cfg, "protocol.shear_revolutions", cell["shear_revolutions"])
    set_path(cfg, "output.snapshots", dict(cell["snapshots"]))
    set_path(cfg, "output.contacts", bool(cell.get("contacts", False)))
    set_path(cfg, "numerics", {"integrator": p.integrator, "tc_over_dt": p.tc_over_dt})
    d_small = cfg.get("species", [{}])[0].get("diameter", 7.42e-3)
    skin = (p.skin if p.skin is not None else 0.1) * d_small
    if p.skin is not None or p.near_skin is not None:
        set_path(cfg, "numerics.skin", skin)
    if p.near_skin is not None:
        set_path(cfg, "numerics.near_skin", p.near_skin * skin)
    cfg = normalise_numbers(drop_nulls(cfg), ints)
    errors = sorted(validator.iter_errors(cfg), key=lambda e: list(e.path))
    if errors:
        e = errors[0]
        raise TradeoffError(f"cell point {p.id}: kernel config invalid at "
                            f"{'.'.join(str(x) for x in e.path) or '(top level)'}: {e.message}")
    return cfg


def reduce_settings(tc, wf_config):
    """The workflow's reduce settings with every window replaced by the cell's."""
    s = copy.deepcopy(wf_config["reduce"])
    w = dict(tc["cell"]["window"])
    # every averaging window (a {start, end, spacing} mapping), so a window added to the
    # workflow's reduce settings later (far_field) cannot point past the cell's shorter run
    for key, value in s.items():
        if isinstance(value, dict) and {"start", "spacing"} <= set(value):
            s[key] = dict(w)
    s["stress_snapshot"] = w["start"]
    return s
