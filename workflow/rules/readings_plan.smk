# The jamming scan's points and their kernel configs (functions only: the rules are in readings.smk).

JAMMING = config["readings"]["jamming"]
JAMMING_POINTS = [f"mu{mu:g}_phi{phi:g}" for mu in JAMMING["mu"] for phi in JAMMING["phi"]]


def jamming_config_text(wildcards):
    import copy
    import re
    m = re.fullmatch(r"mu([0-9.e-]+)_phi([0-9.e-]+)", wildcards.point)
    mu, phi = float(m.group(1)), float(m.group(2))
    ref = next(p.run_id for p in PLAN.studies["reference"].points)
    cfg = copy.deepcopy(PLAN.runs[ref])
    for key in ("mu_disk", "mu_wall", "mu_bump"):
        cfg["contact"][key] = mu
    for sp in cfg["species"]:
        sp.pop("count", None)
    cfg["fill"].update({"phi": phi, "phi_definition": "geometric"})
    # the compressed state is measured before the shear starts; a few steps of shear close the run
    cfg["protocol"].pop("shear_time", None)
    cfg["protocol"]["shear_revolutions"] = 0.001
    cfg["output"] = {"snapshots": {"start": 0.0, "interval": 0.01, "count": 1}, "contacts": False}
    return json.dumps(cfg, indent=2, sort_keys=True)
