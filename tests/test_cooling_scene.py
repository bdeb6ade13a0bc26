"""The cooling scene through the workflow (`snakemake cooling`, workflow/rules/scenes.smk): its run
files are read by the contract with the measured phase "cooling", and the gas cools as Haff's law
says (shearcell_analysis/haff.py); the formula's pieces against hand values."""
import json

import numpy as np
import pytest

from conftest import ROOT, snakemake
from shearcell_analysis import haff
from shearcell_analysis.contract import read_run

KERNEL = ROOT / "build" / "bin" / "shearcell"


def test_enskog_tau_and_the_fit_against_hand_values():
    # Henderson at phi = 0.2: (1 - 0.0875) / 0.64
    assert haff.chi_henderson(0.2) == pytest.approx(0.9125 / 0.64)
    # tau = 2 / ((1 - e^2) sigma n chi sqrt(pi T0 / m)), by hand for e = 0.8, sigma = 0.01, n = 1000
    phi = 1000 * np.pi * 0.01 ** 2 / 4
    want = 2 / (0.36 * 0.01 * 1000 * haff.chi_henderson(phi) * np.sqrt(np.pi * 2e-6 / 4e-4))
    assert haff.tau(0.8, 0.01, 1000.0, 2e-6, 4e-4) == pytest.approx(want)
    # the line through the origin recovers the tau of an exact Haff curve, and not another's
    t = np.linspace(0.1, 4.0, 40)
    assert haff.fitted_tau(t, haff.law(t, 1.7)) == pytest.approx(1.7)
    assert haff.fitted_tau(t, haff.law(t, 1.7) * 1.05) != pytest.approx(1.7, rel=1e-3)


@pytest.mark.skipif(not KERNEL.exists(), reason="needs the built kernel (./install.sh)")
def test_cooling_target_runs_the_scene_and_meets_haff(workdir):
    gas = json.loads((ROOT / "examples" / "cooling.json").read_text())
    gas["species"] = [{"count": 900}, {"count": 0}]
    gas["walls"]["outer"]["radius"] = 0.3
    gas["cooling"]["time"] = 3.0
    gas["output"]["snapshots"] = {"interval": 1.0, "count": 3}
    (workdir / "gas.json").write_text(json.dumps(gas))
    (workdir / "cooling.yaml").write_text("scenes:\n  cooling:\n    config: gas.json\n    seeds: 2\n")
    res = snakemake(["cooling", "--cores", "2", "--configfile", "config/paper.yaml", "cooling.yaml",
                     "--config", f"kernel_bin={KERNEL}"], workdir, timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    run = read_run(workdir / "results/scenes/cooling/s2/run.h5")
    assert run.measured == "cooling" and run.measured_start == 0.0
    assert [p.name for p in run.phases] == ["cooling"]
    assert run.config["seed"] == 2 and np.allclose(run.time, [0.0, 1.0, 2.0], atol=1e-3)
    out = json.loads((workdir / "results/scenes/cooling.json").read_text())
    assert len(out["runs"]) == 2
    # the fitted tau within 12 % of Enskog's in each seed: a gas of 900 disks, whose walls take a
    # larger share of the collisions and cool it faster (0.934 and 0.941 measured; the example's
    # 2900 disks: 0.97-1.01, docs/model.md)
    for row in out["runs"]:
        assert row["ratio"] == pytest.approx(1.0, abs=0.12), row
    assert (workdir / "results/scenes/cooling.png").stat().st_size > 1000
