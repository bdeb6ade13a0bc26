# The jamming scan's points and their kernel configs (functions only: the rules are in readings.smk).
# A point is mu<mu>_phi<phi>_s<seed>: the reference run's kernel config filled to geometric phi,
# with friction mu on every contact, kernel seed <seed>; sheared (readings.jamming.shear) when
# mu is one of sheared_mu, else ended right after relaxation (docs/jammed.md).

JAMMING = config["readings"]["jamming"]


def _seeds(n):
    # seeds as the studies draw them, kernel.seed + seed_offset + k (docs/statistics.md)
    first = int(config["kernel"].get("seed", 1)) + int(config.get("seed_offset", 0))
    return [first + k for k in range(int(n))]


JAMMING_POINTS = [f"mu{mu:g}_phi{phi:g}_s{seed}" for mu in JAMMING["mu"] for phi in JAMMING["phi"]
                  for seed in _seeds(JAMMING["seeds"])]
JAMMING_RUNS = [f"results/readings/jamming/{p}/run.h5" for p in JAMMING_POINTS]


def jamming_point(name):
    """(mu, phi, seed) of a point's name."""
    import re
    m = re.fullmatch(r"mu([0-9.e-]+)_phi([0-9.e-]+)_s([0-9]+)", name)
    return float(m.group(1)), float(m.group(2)), int(m.group(3))


def _reference_config(seed, sheared):
    """The reference run's kernel config with kernel seed `seed`, sheared and sampled as the scan
    shears (readings.jamming.shear), or ended right after relaxation."""
    import copy
    ref = next(p.run_id for p in PLAN.studies["reference"].points)
    cfg = copy.deepcopy(PLAN.runs[ref])
    cfg["seed"] = seed
    cfg["protocol"].pop("shear_time", None)
    if sheared:
        shear = JAMMING["shear"]
        cfg["protocol"]["shear_revolutions"] = shear["revolutions"]
        cfg["output"] = {"snapshots": dict(shear["snapshots"]), "contacts": False}
    else:
        # the compressed state is measured before the shear starts; a few steps of shear close the run
        cfg["protocol"]["shear_revolutions"] = 0.001
        cfg["output"] = {"snapshots": {"start": 0.0, "interval": 0.01, "count": 1}, "contacts": False}
    return cfg


def jamming_config_text(wildcards):
    mu, phi, seed = jamming_point(wildcards.point)
    cfg = _reference_config(seed, any(abs(mu - m) < 1e-12 for m in JAMMING["sheared_mu"]))
    for key in ("mu_disk", "mu_wall", "mu_bump"):
        cfg["contact"][key] = mu
    cfg["fill"].update({"phi": phi, "phi_definition": "geometric"})
    return json.dumps(cfg, indent=2, sort_keys=True)


# The candidate preparations of Table II's cell (docs/jammed.md, "What jammed the paper's 2911
# disks"): the reference run with each candidate's `set`, sheared as the scan, `seeds` seeds.
PREPARATIONS = config["readings"]["preparations"]
PREPARATION_POINTS = [f"{name}_s{seed}" for name in PREPARATIONS["candidates"]
                      for seed in _seeds(PREPARATIONS["seeds"])]
PREPARATION_RUNS = [f"results/readings/preparations/{p}/run.h5" for p in PREPARATION_POINTS]


def preparation_point(name):
    """(candidate, seed) of a point's name."""
    stem, seed = name.rsplit("_s", 1)
    return stem, int(seed)


def preparation_config_text(wildcards):
    from workflow.lib.plan import set_path
    name, seed = preparation_point(wildcards.point)
    cfg = _reference_config(seed, True)
    for dotted, value in (PREPARATIONS["candidates"][name].get("set") or {}).items():
        set_path(cfg, dotted, value)
    return json.dumps(cfg, indent=2, sort_keys=True)


def jamming_literal_fill():
    """(phi, phi_definition) of the reference run's fill, for the literal cell's mark on the
    scan's figure (its geometric phi follows from any scan run's derived phi_paper)."""
    ref = next(p.run_id for p in PLAN.studies["reference"].points)
    fill = PLAN.runs[ref].get("fill", {})
    return [fill.get("phi"), fill.get("phi_definition", "paper")]
