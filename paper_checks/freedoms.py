"""The degrees of freedom of a check (claims.yaml `freedoms`) and the variants of the check that
their alternatives make.

Each freedom is a choice the check makes (a band, a window, a bound, a comparison set, a bin
width, a quantity, a figure's scale, the ensemble). It is either fixed by the paper
(`fixed_by`: the words that fix it, a quote the quote checker verifies; `fixed_by_figure`: a
figure of the file's `figures`, whose drawing fixes it) or chosen by us (`rule`:
the name of an entry of the file's `rules`, which says how the text and the figures as drawn fix
the default; one rule wherever the same words recur). `at` names where the value sits in the
check (a dotted path into the entry, e.g. quantity.args.r_range, or a list of them) and
`default` is that value, so the file cannot say one thing and do another. A chosen freedom lists
its reasonable alternatives (or takes its rule's); each alternative is a value for `at`, or
`{label, set: {path: value}}` (value null removes the key), or `{label, reading: <name>}`, a
reduction of another config (config/readings/<name>.yaml) whose results tree is judged instead.
"""
from __future__ import annotations

import copy
import json
from dataclasses import dataclass

KINDS = ("band", "window", "position", "bound", "comparison", "bins", "quantity", "statistic",
         "scale", "ensemble")


def get(doc, path):
    node = doc
    for key in path.split("."):
        if not isinstance(node, dict) or key not in node:
            raise KeyError(path)
        node = node[key]
    return node


def put(doc, path, value):
    """Set (value None: remove) the dotted path in doc, creating dicts on the way."""
    keys = path.split(".")
    node = doc
    for key in keys[:-1]:
        node = node.setdefault(key, {})
    if value is None:
        node.pop(keys[-1], None)
    else:
        node[keys[-1]] = copy.deepcopy(value)


def paths(freedom) -> list[str]:
    at = freedom.get("at")
    if at is None:
        return []
    return [at] if isinstance(at, str) else list(at)


def current(freedom, claim):
    """The value(s) the check holds at the freedom's `at` (None where a path is absent)."""
    out = []
    for p in paths(freedom):
        try:
            out.append(get(claim, p))
        except KeyError:
            out.append(None)
    if isinstance(freedom.get("at"), str):
        return out[0]
    return out


def _as_set(freedom, value) -> dict:
    ps = paths(freedom)
    if len(ps) == 1:
        return {ps[0]: value}
    if not isinstance(value, list) or len(value) != len(ps):
        raise ValueError(f"freedom {freedom['name']!r}: an alternative for {ps} needs {len(ps)} values, got {value!r}")
    return dict(zip(ps, value))


def _fmt(v) -> str:
    if isinstance(v, float):
        return f"{v:g}"
    if isinstance(v, list):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    return json.dumps(v, ensure_ascii=False) if isinstance(v, (dict, str)) else str(v)


@dataclass
class Alternative:
    freedom: str
    label: str
    set: dict            # path -> value (None removes), empty for a reading
    reading: str = ""    # name of a config/readings overlay, judged on its own results tree

    def apply(self, claim) -> dict:
        c = copy.deepcopy(claim)
        for p, v in self.set.items():
            put(c, p, v)
        return c


def rule_alternatives(freedom, rule) -> list:
    """The rule's alternatives for this freedom: a band rule keeps the check's own start where
    the check departs from the rule's (with a reason) and varies the end."""
    alts = rule.get("alternatives", [])
    default = freedom.get("default")
    if rule.get("kind") == "band" and isinstance(default, list) and len(default) == 2 \
            and rule.get("default") and default[0] != rule["default"][0]:
        return [[default[0], a[1]] for a in alts if isinstance(a, list)] + [a for a in alts if not isinstance(a, list)]
    return alts


def alternatives(freedom, rules) -> list[Alternative]:
    """Every alternative of a chosen freedom (none for a fixed one)."""
    if "rule" not in freedom:
        return []
    raw = freedom.get("alternatives")
    if raw is None:
        raw = rule_alternatives(freedom, rules[freedom["rule"]])
    out = []
    for a in raw:
        if isinstance(a, dict) and "reading" in a:
            out.append(Alternative(freedom["name"], a.get("label", f"reading {a['reading']}"), {}, a["reading"]))
        elif isinstance(a, dict) and "set" in a:
            out.append(Alternative(freedom["name"], a["label"], dict(a["set"])))
        else:
            out.append(Alternative(freedom["name"], f"{freedom['name']} {_fmt(a)}", _as_set(freedom, a)))
    return out


def all_alternatives(claim, rules) -> list[Alternative]:
    return [a for fr in claim.get("freedoms", []) for a in alternatives(fr, rules)]


def problems(doc) -> list[str]:
    """What is wrong with the file's freedoms and rules (an empty list when nothing is)."""
    rules = doc.get("rules", {})
    out = []
    for name, r in rules.items():
        if "default" in r and r.get("kind") == "band" and not (isinstance(r["default"], list) and len(r["default"]) == 2):
            out.append(f"rule {name}: a band rule's default is [lo, hi]")
    for c in doc["claims"]:
        cid = c["id"]
        seen = set()
        for fr in c.get("freedoms", []):
            where = f"{cid} / {fr.get('name')}"
            if fr["name"] in seen:
                out.append(f"{where}: two freedoms of one name")
            seen.add(fr["name"])
            fixed = ("fixed_by" in fr) + ("fixed_by_figure" in fr)
            if fixed + ("rule" in fr) != 1:
                out.append(f"{where}: needs exactly one of rule (chosen by us), fixed_by (the paper's words) "
                           "and fixed_by_figure (a figure of `figures`)")
                continue
            if "fixed_by_figure" in fr and fr["fixed_by_figure"] not in doc.get("figures", {}):
                out.append(f"{where}: unknown figure {fr['fixed_by_figure']!r}")
            if fixed and ("alternatives" in fr or "no_alternative" in fr):
                out.append(f"{where}: a freedom the paper fixes has no alternatives")
            if "rule" in fr and fr["rule"] not in rules:
                out.append(f"{where}: unknown rule {fr['rule']!r}")
                continue
            if "at" in fr and "default" in fr:
                have = current(fr, c)
                if have != fr["default"]:
                    out.append(f"{where}: default {fr['default']!r} but the check holds {have!r} at {fr['at']}")
            if "rule" in fr:
                rule = rules[fr["rule"]]
                if "default" in rule and "default" in fr and fr["default"] != rule["default"] and not fr.get("reason"):
                    out.append(f"{where}: default {fr['default']!r} departs from rule {fr['rule']}'s "
                               f"{rule['default']!r} without a reason")
                try:
                    alts = alternatives(fr, rules)
                except ValueError as e:
                    out.append(f"{where}: {e}")
                    continue
                if not alts and not fr.get("no_alternative"):
                    out.append(f"{where}: a chosen freedom needs alternatives or no_alternative (why none)")
                for a in alts:
                    if not a.reading and not a.set:
                        out.append(f"{where}: alternative {a.label!r} sets nothing")
    return out
