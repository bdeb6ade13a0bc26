"""The jamming scan's and the candidate preparations' kernel configs (workflow/rules/readings*.smk):
each is the reference run's config with only what its point names changed (docs/jammed.md)."""
import json

from conftest import snakemake
from plan_helpers import merged, plan_of


def _config(workdir, path):
    res = snakemake([path, "--cores", "1"], workdir, timeout=300)
    assert res.returncode == 0, res.stderr[-3000:]
    return json.loads((workdir / path).read_text())


def _reference():
    plan = plan_of(merged())
    ref = plan.studies["reference"].points[0].run_ids[0]
    return plan.runs[ref]


def _without(cfg, *dotted):
    import copy
    out = copy.deepcopy(cfg)
    for d in dotted:
        node = out
        *head, last = d.split(".")
        for k in head:
            node = node.setdefault(k, {})
        node.pop(last, None)
    return out


def test_scan_points_change_only_phi_mu_seed_and_the_schedule(workdir):
    ref = _reference()
    sheared = _config(workdir, "results/readings/jamming/mu0.44_phi0.8225_s2/config.json")
    rest = _config(workdir, "results/readings/jamming/mu0_phi0.81_s3/config.json")
    assert sheared["seed"] == 2 and rest["seed"] == 3
    assert sheared["fill"] == {**ref["fill"], "phi": 0.8225, "phi_definition": "geometric"}
    assert sheared["contact"]["mu_disk"] == sheared["contact"]["mu_bump"] == 0.44
    assert rest["contact"]["mu_disk"] == rest["contact"]["mu_wall"] == 0.0
    # sheared through revolution 2, a snapshot every 2 s; the other mu end after relaxation
    assert sheared["protocol"]["shear_revolutions"] == 2
    assert sheared["output"]["snapshots"] == {"start": 62.8, "interval": 2.0, "count": 32}
    assert rest["protocol"]["shear_revolutions"] < 0.01
    keep = ("seed", "fill.phi", "fill.phi_definition", "contact.mu_disk", "contact.mu_wall", "contact.mu_bump",
            "protocol.shear_revolutions", "output")
    assert _without(sheared, *keep) == _without(ref, *keep)


def test_preparation_points_are_the_reference_with_their_keys(workdir):
    ref = _reference()
    keep = ("seed", "protocol.shear_revolutions", "output")
    literal = _config(workdir, "results/readings/preparations/literal_s1/config.json")
    assert _without(literal, *keep) == _without(ref, *keep)
    spring = _config(workdir, "results/readings/preparations/static_friction_spring_s3/config.json")
    assert spring["seed"] == 3
    assert spring["protocol"]["preparation_tangential_law"] == "spring" and spring["contact"]["alpha"] == 0.5
    assert _without(spring, *keep, "protocol.preparation_tangential_law", "contact.alpha") == _without(ref, *keep, "contact.alpha")
    stepped = _config(workdir, "results/readings/preparations/compression_stepped_s2/config.json")
    assert (stepped["protocol"]["compression_steps"], stepped["protocol"]["compression_pause"]) == (4, 2.0)
