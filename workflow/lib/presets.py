"""Named numerical settings (`preset: fast | paper | converged`), measured by the trade-off
sweep (snakemake tradeoff; docs/accuracy.md, where the numbers behind each value are).

A workflow config's top-level `preset` fills the kernel keys below into every run's kernel
config where neither the config's `kernel` section nor a run's or study's `set` gives the key
(an explicit key wins; a config that sets numerics.dt keeps it, and no t_c/dt is added). The
plan writes the keys themselves into the run config, so a run id names the setting it ran.
"""

# name -> {dotted kernel key: value}; docs/accuracy.md "Presets" gives the measurement of each.
PRESETS = {
    # the cheapest setting whose reference-cell profiles stay inside the seed-to-seed spread:
    # Verlet at the floor (Euler at 10 is inside too and costs the same per step; its contact
    # time is 3.5 times as far off)
    "fast": {"numerics.integrator": "verlet", "numerics.tc_over_dt": 10.0},
    # Table II of the paper
    "paper": {"numerics.integrator": "verlet", "numerics.tc_over_dt": 60.0},
    # the sweep's reference setting (t_c/dt = 200)
    "converged": {"numerics.integrator": "verlet", "numerics.tc_over_dt": 200.0},
}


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
