"""Named numerical settings (`preset: fast | paper | converged`), measured by the trade-off
sweep (snakemake tradeoff; docs/accuracy.md, where the numbers behind each value are).

A workflow config's top-level `preset` fills the kernel keys below into every run's kernel
config where neither the config's `kernel` section nor a run's or study's `set` gives the key
(an explicit key wins; a config that sets numerics.dt keeps it, and no t_c/dt is added). The
plan writes the keys themselves into the run config, so a run id names the setting it ran.
"""
from pathlib import Path

import yaml

# name -> {dotted kernel key: value}. The kernel's table (kernel/src/numerics/presets.hpp) is the
# only place they are written; its generated schema carries them as numerics.preset's
# x-presets, so the workflow's `preset` and the kernel's numerics.preset cannot drift apart.
KERNEL_SCHEMA = Path(__file__).resolve().parents[1] / "schemas" / "kernel.schema.yaml"


def _load_presets(path=KERNEL_SCHEMA):
    with open(path) as f:
        schema = yaml.safe_load(f)
    prop = schema["properties"]["numerics"]["properties"]["preset"]
    return {name: dict(keys) for name, keys in prop["x-presets"].items()}


PRESETS = _load_presets()


class PresetError(ValueError):
    """An unknown preset name; the message names the key."""


def _get(cfg, dotted):
    node = cfg
    for k in dotted.split("."):
        if not isinstance(node, dict) or k not in node:
            return None
        node = node[k]
    return node


def preset_keys(name, key="preset"):
    """The {dotted key: value} a preset stands for (`key`: where the name was given)."""
    if name not in PRESETS:
        raise PresetError(f"{key}: unknown preset '{name}' (the presets are {', '.join(sorted(PRESETS))})")
    return dict(PRESETS[name])


def apply_preset(cfg, name, set_path, key="preset"):
    """Fill the preset's keys into kernel config `cfg` where it does not set them already."""
    if name is None:
        return cfg
    for dotted, value in preset_keys(name, key).items():
        if _get(cfg, dotted) is not None:
            continue            # an explicit key wins
        if dotted == "numerics.tc_over_dt" and _get(cfg, "numerics.dt") is not None:
            continue            # dt given: t_c/dt is exclusive with it
        set_path(cfg, dotted, value)
    return cfg
