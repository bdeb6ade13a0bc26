"""The e_n reading (docs/readings.md): can gamma_n be chosen so that the head-on
collision itself, under the paper's normal law, rebounds with Table II's e_n = 0.3 or Fig. 6's
e_n = 0.2? No: with the dissipative force dropped wherever the total would attract, the spring
returns the energy still stored at that moment, and the rebound never falls below ~0.30 for any
underdamped gamma_n. So the paper's e_n values are the small-eta formula's, which is what Table II's
gamma_n = 0.19 satisfies (0.28), and the formula reading stays. Measured with the kernel itself:
its derived e_n_exact and a collision it integrates."""
import copy
import json
import subprocess
from pathlib import Path

import h5py
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
KERNEL = ROOT / "build" / "bin" / "shearcell"
TWO_DISKS = json.loads((ROOT / "examples" / "two_disks.json").read_text())
M_SMALL = 0.0036 / 9.81                    # m = G/g of a small disk (Table II)
GAMMA_CRIT = 2 * np.sqrt(352.1 * M_SMALL / 2)   # critical damping of a small-small pair

pytestmark = pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built (./install.sh)")


def derived(cfg, tmp_path):
    p = tmp_path / "c.json"
    p.write_text(json.dumps(cfg))
    out = subprocess.run([str(KERNEL), "validate", str(p)], capture_output=True, text=True, check=True, timeout=60)
    return json.loads(out.stdout)["derived"]["pairs"]["small-small"]


def with_gamma(gamma):
    cfg = copy.deepcopy(TWO_DISKS)
    cfg["contact"].pop("e_n", None)
    cfg["contact"]["gamma_n"] = float(gamma)
    # a fixed step: tc_over_dt takes the small-eta t_c, which grows without bound towards
    # critical damping while the real contact stays ~2.3 ms (it would under-resolve it)
    cfg["numerics"] = {"dt": 5e-6}
    return cfg


def test_table2_gamma_gives_formula_0_28_but_a_rebound_of_0_48(tmp_path):
    d = derived(with_gamma(0.19), tmp_path)
    assert d["e_n"] == pytest.approx(0.282, abs=0.001)
    assert d["e_n_exact"] == pytest.approx(0.479, abs=0.001)


def test_no_underdamped_gamma_rebounds_below_0_30(tmp_path):
    exact = [derived(with_gamma(f * GAMMA_CRIT), tmp_path)["e_n_exact"] for f in (0.2, 0.4, 0.6, 0.8, 0.9, 0.99, 0.999)]
    assert all(np.diff(exact) < 0)          # more damping, less rebound ...
    assert min(exact) > 0.30                # ... but never the 0.3 of Table II, let alone 0.2
    assert min(exact) < 0.31                # the floor is ~0.303 at critical damping


def test_the_integrated_collision_has_the_floor_too(tmp_path):
    """The kernel's own head-on collision at 0.99 of critical damping rebounds at 0.30, as the
    exact solution (0.304) says, with a step of 1/460 of the contact."""
    cfg = with_gamma(0.99 * GAMMA_CRIT)
    p, out = tmp_path / "c.json", tmp_path / "c.h5"
    p.write_text(json.dumps(cfg))
    subprocess.run([str(KERNEL), "run", str(p), "-o", str(out)], check=True, capture_output=True, timeout=120)
    with h5py.File(out, "r") as f:
        v = f["particles/disks/velocity/value"][()]
    v_in = v[0, 1, 0] - v[0, 0, 0]           # approach speed (disk 1 moves left, disk 0 right)
    v_out = v[-1, 1, 0] - v[-1, 0, 0]
    e = -v_out / v_in
    assert e == pytest.approx(0.304, abs=0.006)
