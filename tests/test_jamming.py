"""The jamming scan's rule (shearcell_analysis.jamming, docs/jammed.md) on states and rows whose
outcome is known by hand."""
import numpy as np
import pytest

from shearcell_analysis import jamming
from shearcell_analysis import packing_state as ps

CRIT = {"r_min": 6.6, "load_fraction": 0.9, "z_backbone": 3.0, "load_outer": 1e-3}
GOOD = {"outside_load_fraction": 0.95, "outside_Z_backbone": 3.4, "load_outer": 0.2}


@pytest.mark.parametrize("key,value", [("outside_load_fraction", 0.89), ("outside_Z_backbone", 2.9),
                                       ("load_outer", 9e-4)])
def test_each_threshold_fails_a_state_alone(key, value):
    assert jamming.state_passes(GOOD, CRIT)
    assert not jamming.state_passes({**GOOD, key: value}, CRIT)


def test_onset_is_where_every_larger_phi_passes():
    phis = np.array([0.80, 0.81, 0.82, 0.83, 0.84])
    # a lucky pass at 0.80 below a failure at 0.81 does not set the onset
    assert jamming.onset(phis, [True, False, True, True, True]) == 0.82
    assert jamming.onset(phis, [False] * 4 + [True]) == 0.84
    assert jamming.onset(phis, [True] * 4 + [False]) is None
    # the order of the rows does not matter
    assert jamming.onset(phis[::-1], [True, True, True, False, True]) == 0.82


def _row(mu, phi, seed, rest_ok, shear_ok=None, disks=100):
    nums = {k: 1.0 for k in jamming.STATE_NUMBERS}
    r = {"mu": mu, "phi": phi, "seed": seed, "disks": disks, "phi_geometric": phi, "rest": nums,
         "rest_passes": rest_ok}
    if shear_ok is not None:
        r.update({"sheared_min": nums, "sheared_mean": nums, "sheared_passes": shear_ok})
    return r


def test_calibrated_point_needs_every_seed_from_there_on():
    phis = [0.80, 0.81, 0.82, 0.83]
    passing = {1: [False, True, True, True], 2: [False, False, True, True], 3: [False, True, False, True]}
    rows = [_row(0.44, p, s, True, ok[k], disks=2900 + 10 * k) for s, ok in passing.items() for k, p in enumerate(phis)]
    rows += [_row(0.0, p, s, p >= 0.82) for s in (1, 2, 3) for p in phis]
    out = jamming.summarise(rows, 0.44)
    # seed 3 fails at 0.82, so every seed passes from 0.83 on only
    assert out["calibrated"]["phi"] == 0.83 and out["calibrated"]["disks"] == [2930]
    sheared = next(o for o in out["onsets"] if o["mu"] == 0.44 and o["phase"] == "sheared")
    assert sheared["per_seed"] == {1: 0.81, 2: 0.82, 3: 0.83}
    assert sheared["phi_J"] == pytest.approx(0.82) and sheared["phi_J_se"] == pytest.approx(np.std([0.81, 0.82, 0.83], ddof=1) / np.sqrt(3))
    rest0 = next(o for o in out["onsets"] if o["mu"] == 0.0 and o["phase"] == "rest")
    assert rest0["phi_J"] == pytest.approx(0.82)
    assert not any(o["mu"] == 0.0 and o["phase"] == "sheared" for o in out["onsets"])
    point = next(e for e in out["points"] if e["mu"] == 0.44 and e["phi"] == 0.82)
    assert point["sheared_passing"] == 2 and point["seeds"] == 3


def test_no_calibration_when_the_largest_phi_fails():
    rows = [_row(0.44, p, s, True, p < 0.83) for s in (1, 2) for p in (0.81, 0.82, 0.83)]
    assert jamming.summarise(rows, 0.44)["calibrated"] is None


def test_outside_counts_only_disks_beyond_r_min_but_rattlers_over_all():
    d = 0.008
    walls = {"inner": {"radius": 0.05, "bump_radius": 0.0, "bump_offset": 0.0, "bump_angle0": np.zeros(0)},
             "outer": {"radius": 0.5, "bump_radius": 0.0, "bump_offset": 0.0, "bump_angle0": np.zeros(0)}}
    # a hexagon (load-bearing) far out, and a straight chain of three (rattlers) near the ring
    s = d - 1e-5
    ang = np.radians(np.arange(6) * 60.0)
    far = np.array([0.05 + 20 * d, 0.0])
    hexagon = np.vstack([far, far + s * np.column_stack([np.cos(ang), np.sin(ang)])])
    chain = np.array([[0.0, 0.05 + 2 * d + k * s] for k in range(3)])
    pos = np.vstack([hexagon, chain])
    st = ps.state(pos, np.full(len(pos), d / 2), walls, k_n=350.0, d_small=d, outside=6.6)
    assert st["outside_disks"] == 7
    assert st["outside_load_fraction"] == 1.0
    # the centre holds 6, each rim disk 3: all with load-bearing partners
    assert st["outside_Z_backbone"] == pytest.approx((6 + 6 * 3) / 7)
    assert st["load_fraction"] == pytest.approx(7 / 10)


def test_backbone_contacts_leave_out_rattlers():
    d = 0.008
    walls = {"inner": {"radius": 0.05, "bump_radius": 0.0, "bump_offset": 0.0, "bump_angle0": np.zeros(0)},
             "outer": {"radius": 0.5, "bump_radius": 0.0, "bump_offset": 0.0, "bump_angle0": np.zeros(0)}}
    s = d - 1e-5
    ang = np.radians(np.arange(6) * 60.0)
    c = np.array([0.3, 0.0])
    hexagon = np.vstack([c, c + s * np.column_stack([np.cos(ang), np.sin(ang)])])
    # one more disk touching a single rim disk: a rattler, whose contact carries no load
    extra = hexagon[1] + np.array([s, 0.0])
    pos = np.vstack([hexagon, extra])
    st = ps.state(pos, np.full(len(pos), d / 2), walls, k_n=350.0, d_small=d, outside=0.0)
    assert st["outside_load_fraction"] == pytest.approx(7 / 8)
    assert st["outside_Z_backbone"] == pytest.approx((6 + 6 * 3) / 7)
    assert st["Z"] == pytest.approx((6 + 6 * 3 + 2) / 8)
