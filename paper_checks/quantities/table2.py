"""Claim 1: Table II's t_c and e_n follow from k_n, gamma_n and the masses.

The kernel reports them in each run's `derived` attribute; its exact nesting is the kernel's
business, so we look for the entry of the requested pair by its name or species indices.
"""
from __future__ import annotations

from . import quantity
from ..values import NotComputable, Scalar

PAIR_NAMES = {
    "small-small": {"small-small", "0-0", "00", "s-s", "0_0", "small_small"},
    "disk-wall": {"disk-wall", "wall", "small-wall", "0-wall", "disk_wall", "small_wall"},
}


def _entries(node, path=()):
    """Every dict holding a t_c, with the keys that lead to it."""
    if isinstance(node, dict):
        if "t_c" in node:
            yield path, node
        for k, v in node.items():
            yield from _entries(v, path + (str(k),))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _entries(v, path + (str(i),))


def _matches(path, entry, pair):
    names = PAIR_NAMES[pair]
    labels = {p.lower() for p in path}
    for key in ("pair", "name", "label"):
        if isinstance(entry.get(key), str):
            labels.add(entry[key].lower())
    species = entry.get("species")
    if pair == "small-small" and isinstance(species, list) and list(species) == [0, 0]:
        return True
    return bool(labels & names)


def derived_entry(derived, pair):
    found = [e for p, e in _entries(derived) if _matches(p, e, pair)]
    if not found:
        raise NotComputable(f"`derived` has no entry for pair {pair!r}: {derived}")
    return found[0]


def species0_pair(res, study, pair):
    """The kernel names pairs after the species ("small-small", "small-wall"): use the
    config's species-0 name when the study has one."""
    try:
        name = res.attrs_json(study, "config")["species"][0]["name"]
    except (NotComputable, KeyError, IndexError, TypeError):
        return pair
    return f"{name}-{name}" if pair == "small-small" else f"{name}-wall"


@quantity("derived_contact")
def derived_contact(res, key, study="reference", pair="small-small"):
    derived = res.attrs_json(study, "derived")
    pairs = derived.get("pairs") if isinstance(derived, dict) else None
    named = species0_pair(res, study, pair)
    if isinstance(pairs, dict) and named in pairs:
        entry = pairs[named]
    else:
        entry = derived_entry(derived, pair)
    if key not in entry:
        raise NotComputable(f"`derived` entry for {pair} has no {key!r}")
    return Scalar(float(entry[key]), 0.0, {"pair": pair, "entry": entry})


@quantity("time_step")
def time_step(res, study="reference"):
    """dt of the run: the kernel's derived dt, else numerics.dt, else t_c / numerics.tc_over_dt."""
    derived = res.attrs_json(study, "derived")
    if isinstance(derived, dict) and derived.get("dt"):
        return Scalar(float(derived["dt"]), 0.0, {"from": "derived.dt"})
    num = res.attrs_json(study, "config").get("numerics", {})
    if num.get("dt") is not None:
        return Scalar(float(num["dt"]), 0.0, {"from": "numerics.dt"})
    if num.get("tc_over_dt") is None:
        raise NotComputable("config has neither numerics.dt nor numerics.tc_over_dt")
    tc = derived_entry(res.attrs_json(study, "derived"), "small-small")["t_c"]
    return Scalar(float(tc) / float(num["tc_over_dt"]), 0.0,
                  {"from": "t_c / numerics.tc_over_dt", "tc_over_dt": num["tc_over_dt"]})
