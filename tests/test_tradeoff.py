"""The speed/accuracy sweep (workflow/rules/tradeoff.smk, docs/accuracy.md): its exact collision
against closed forms and the kernel, its measurements on synthetic data, its plan, and (marked
smoke) the whole `tradeoff` target on the smoke variant."""
import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT, snakemake

sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
import tradeoff_collect  # noqa: E402
import tradeoff_plan  # noqa: E402
import tradeoff_twobody as tb  # noqa: E402
from workflow.lib.plan import load_yaml  # noqa: E402

KERNEL = ROOT / "build" / "bin" / "shearcell"
needs_kernel = pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built")

K, M = 352.1, tb.SMALL_MASS / 2


def test_undamped_collision_is_half_a_period():
    t, e, t1 = tb.exact_collision(K, 0.0, M)
    assert t == pytest.approx(math.pi * math.sqrt(M / K), rel=1e-9)
    assert e == pytest.approx(1.0, abs=1e-9)
    assert t1 >= t * (1 - 1e-6)      # the force vanishes only where the contact closes


def test_critically_damped_collision_has_closed_forms():
    # x = v0 t exp(-w t): the force k x + g x' vanishes at w t = 2, where x' = -v0 e^-2 and
    # x = 2 v0 e^-2 / w. Clamp: free flight, e = e^-2. Paper: the spring alone returns
    # the energy, e = e^-2 sqrt(5).
    w = math.sqrt(K / M)
    g = 2 * math.sqrt(K * M)
    t, e, t1 = tb.exact_collision(K, g, M, "clamp")
    assert t1 == pytest.approx(2 / w, rel=1e-8)
    assert e == pytest.approx(math.exp(-2), rel=1e-8)
    assert t == pytest.approx(2 / w + 2 / w, rel=1e-8)       # x1 / |x'1| = 2 / w more
    _, e, _ = tb.exact_collision(K, g, M, "paper")
    assert e == pytest.approx(math.exp(-2) * math.sqrt(5), rel=1e-8)


def test_paper_law_rebounds_more_than_its_formula():
    g = tb.gamma_for_restitution(K, 0.3, M)
    _, e, _ = tb.exact_collision(K, g, M, "paper")
    assert e > 0.45
    _, e_clamp, _ = tb.exact_collision(K, g, M, "clamp")
    assert 0.3 < e_clamp < e         # clamping the attraction away also returns more than the formula


@needs_kernel
@pytest.mark.parametrize("law", ["paper", "clamp"])
@pytest.mark.parametrize("e_n", [0.01, 0.3, 0.9])
def test_exact_collision_agrees_with_the_kernels_derived_values(tmp_path, law, e_n):
    cfg = tb.collision_config("verlet", 60, e_n=e_n, law=law)
    cfg["output"]["snapshots"]["count"] = 0
    v = tb.tk.validate(str(KERNEL), cfg, tmp_path)
    pair = v["derived"]["pairs"]["small-small"]
    t, e, _ = tb.exact_collision(K, v["derived"]["gamma_n"], M, law)
    assert pair["t_c_exact"] == pytest.approx(t, rel=1e-7)
    assert pair["e_n_exact"] == pytest.approx(e, rel=1e-7)


def test_crossings_interpolate_within_the_step():
    dt = 0.1
    t = np.arange(20) * dt
    overlap = 0.47 - np.abs(t - 0.8)
    t_in, t_out = tb.crossings(overlap, dt)
    assert t_in == pytest.approx(0.33, abs=1e-12)
    assert t_out == pytest.approx(1.27, abs=1e-12)


@needs_kernel
def test_collision_measurement_on_the_kernel(tmp_path):
    p = tb.collision_point(str(KERNEL), "verlet", 200, tmp_path, gamma_n=0.19)
    assert p["status"] == "ok" and p["phases"] == tb.PHASES
    assert p["e_n_error_max"] < 0.01 and p["t_c_error_max"] < 0.002
    # one contact-start phase per step fraction: the measured restitutions differ
    assert len(set(round(e, 6) for e in p["e_n_measured"])) > 1
    refused = tb.collision_point(str(KERNEL), "gear", 15, tmp_path / "g", gamma_n=0.19)
    assert refused["status"] == "refused" and "gear" in refused["message"]


def _profiles(vt, spin, phi):
    r = np.linspace(0, 20, 41)
    return (r, np.full_like(r, vt), np.full_like(r, spin), r, np.full_like(r, phi))


def test_norms():
    ranges = {"vt_log": [0.5, 4.0], "spin": [0.0, 6.0], "phi": [0.0, 20.0]}
    a = _profiles(0.1, 0.05, 0.8)
    assert tradeoff_collect.norms(a, a, ranges) == {"vt_log": 0.0, "spin": 0.0, "phi": 0.0}
    b = _profiles(0.01, 0.02, 0.79)
    n = tradeoff_collect.norms(a, b, ranges)
    assert n["vt_log"] == pytest.approx(1.0)
    assert n["spin"] == pytest.approx(0.03)
    assert n["phi"] == pytest.approx(0.01)


def test_plan_of_the_paper_sweep():
    tc = tradeoff_plan.load(ROOT / "config" / "tradeoff.yaml")
    wf = load_yaml(ROOT / "config" / "paper.yaml")
    schema = load_yaml(ROOT / "workflow" / "schemas" / "kernel.schema.yaml")
    pts = tradeoff_plan.cell_points(tc, wf, schema)
    # 3 integrators x 8 ratios, 4 more converged seeds, 6 neighbour-list variants
    assert len(pts) == 24 + 4 + 6
    p = pts["verlet-60-seed1-skin0.2"].kernel
    assert p["numerics"]["skin"] == pytest.approx(0.2 * 7.42e-3)
    assert p["bottom_friction"]["mu"] == 2e-5           # the reference run's
    assert p["protocol"]["shear_revolutions"] == 1 and p["output"]["contacts"] is True
    assert pts["gear-200-seed1"].kernel["numerics"] == {"integrator": "gear", "tc_over_dt": 200.0}
    assert {pts[f"verlet-200-seed{s}"].kernel["seed"] for s in tc["cell"]["seeds"]} == set(tc["cell"]["seeds"])


def test_the_short_sweep_is_its_grid_less_its_skip_list():
    wf = load_yaml(ROOT / "config" / "paper.yaml")
    schema = load_yaml(ROOT / "workflow" / "schemas" / "kernel.schema.yaml")
    tc = tradeoff_plan.load(ROOT / "config" / "tradeoff_short.yaml")
    short = tradeoff_plan.cell_points(tc, wf, schema)
    whole = dict(tc, skip=[])
    full = tradeoff_plan.cell_points(whole, wf, schema)
    assert set(short) == set(full) - set(tc["skip"]) and len(short) == 34 - len(tc["skip"])
    assert all(short[p].kernel == full[p].kernel for p in short)
    # the same points, numerics and cell as config/tradeoff.yaml's where they overlap
    paper = tradeoff_plan.cell_points(tradeoff_plan.load(ROOT / "config" / "tradeoff.yaml"), wf, schema)
    for p in set(short) & set(paper):
        assert short[p].kernel == paper[p].kernel


@pytest.mark.parametrize("skip,match", [(["verlet-200-seed1"], "cannot be skipped"),
                                        (["verlet-60-seed1"], "cannot be skipped"),
                                        (["verlet-200-seed2"], "cannot be skipped"),
                                        (["verlet-61-seed1"], "not cell points")])
def test_skip_refuses_the_reference_points_and_unknown_ids(skip, match):
    tc = tradeoff_plan.load(ROOT / "config" / "tradeoff.yaml")
    tc["skip"] = skip
    wf = load_yaml(ROOT / "config" / "paper.yaml")
    schema = load_yaml(ROOT / "workflow" / "schemas" / "kernel.schema.yaml")
    with pytest.raises(tradeoff_plan.TradeoffError, match=match):
        tradeoff_plan.cell_points(tc, wf, schema)


def test_plan_refuses_a_bad_config(tmp_path):
    bad = load_yaml(ROOT / "config" / "tradeoff.yaml")
    bad["converged"] = {"integrator": "verlet", "tc_over_dt": 500}
    (tmp_path / "t.yaml").write_text(json.dumps(bad))
    with pytest.raises(tradeoff_plan.TradeoffError, match="converged"):
        tradeoff_plan.load(tmp_path / "t.yaml")


@pytest.mark.smoke
@needs_kernel
def test_tradeoff_target_on_the_smoke_variant(workdir):
    res = snakemake(["tradeoff", "--cores", "2", "--configfile", "config/smoke.yaml",
                     "--config", "tradeoff_config=config/tradeoff_smoke.yaml", f"kernel_bin={KERNEL}"],
                    workdir, timeout=3000)
    assert res.returncode == 0, res.stderr[-6000:]
    out = json.loads((workdir / "results/tradeoff/tradeoff.json").read_text())
    cells = {c["id"]: c for c in out["cell"]}
    assert cells["gear-15-seed1"]["status"] == "refused"           # below Gear's floor of 20
    assert cells["verlet-100-seed1"]["norms"] == {"vt_log": 0.0, "spin": 0.0, "phi": 0.0}
    assert cells["verlet-30-seed1-skin0.2"]["identical_to_baseline"]
    assert cells["verlet-30-seed1-near1"]["identical_to_baseline"]
    floor = out["noise_floor"]["norms"]
    assert all(floor[k]["max"] > 0 for k in floor)
    assert all(c["cost"] > 0 for c in out["cell"] if c["status"] == "ok")
    coll = {c["integrator"] + str(c["tc_over_dt"]): c["cases"]["table2"] for c in out["collision"]}
    assert coll["verlet100.0"]["e_n_error_max"] < coll["verlet15.0"]["e_n_error_max"]
    md = (workdir / "results/tradeoff/tradeoff.md").read_text()
    assert "Cheapest setting inside the noise" in md
    png = workdir / "results/tradeoff/tradeoff.png"
    assert png.stat().st_size > 20000
