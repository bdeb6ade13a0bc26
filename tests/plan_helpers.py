"""Load and validate a workflow config exactly as the Snakefile does, then expand it."""
import copy

from conftest import ROOT

from workflow.lib.plan import build_plan, load_yaml, validated

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
KERNEL_SCHEMA = load_yaml(str(ROOT / "workflow" / "schemas" / "kernel.schema.yaml"))


def merged(*overrides):
    """config/paper.yaml with nested overrides applied (like --configfile)."""
    cfg = load_yaml(str(ROOT / "config" / "paper.yaml"))
    for o in overrides:
        _merge(cfg, copy.deepcopy(o))
    return cfg


def _merge(a, b):
    for k, v in b.items():
        if isinstance(v, dict) and isinstance(a.get(k), dict):
            _merge(a[k], v)
        else:
            a[k] = v


def plan_of(cfg):
    cfg, written = validated(cfg, SCHEMA)
    return build_plan(cfg, KERNEL_SCHEMA, written)
