"""shearcell_analysis.packing_state against configurations whose contacts are known by hand."""
import numpy as np
import pytest

from shearcell_analysis import packing_state as ps

A = 0.004          # disk radius (m)
D = 2 * A


def walls(r_in=0.05, r_out=0.2, bumps_in=(), bumps_out=(), b=0.001, offset=0.0):
    return {"inner": {"radius": r_in, "bump_radius": b if len(bumps_in) else 0.0, "bump_offset": offset,
                      "bump_angle0": np.asarray(bumps_in, float)},
            "outer": {"radius": r_out, "bump_radius": b if len(bumps_out) else 0.0, "bump_offset": offset,
                      "bump_angle0": np.asarray(bumps_out, float)}}


def hexagon(centre, overlap):
    """A disk and its six neighbours, every touching pair overlapping by `overlap`."""
    s = D - overlap
    ang = np.radians(np.arange(6) * 60.0)
    return np.vstack([centre, centre + s * np.column_stack([np.cos(ang), np.sin(ang)])])


def test_hexagon_contacts_and_no_rattlers():
    pos = hexagon(np.array([0.1, 0.0]), 1e-5)
    st = ps.state(pos, np.full(7, A), walls(), k_n=350.0, d_small=D)
    # centre: 6 contacts, each rim disk: the centre and its two rim neighbours
    assert st["Z"] == pytest.approx((6 + 6 * 3) / 7)
    assert st["load_fraction"] == 1.0 and st["no_contact_fraction"] == 0.0
    assert st["overlap_mean"] == pytest.approx(1e-5 / D, rel=1e-6)
    assert st["load_inner"] == 0.0 and st["load_outer"] == 0.0


def test_chain_is_all_rattlers_recursively():
    # a straight chain of four: the ends have one contact, then the middle ones lose theirs
    pos = np.array([[0.1 + k * (D - 1e-5), 0.0] for k in range(4)])
    st = ps.state(pos, np.full(4, A), walls(), k_n=350.0, d_small=D)
    assert st["Z"] == pytest.approx(6 / 4)
    assert st["load_fraction"] == 0.0


def test_disk_pressed_on_both_rings_carries_the_ring_load():
    # gap narrower than a diameter: one disk squeezed between the smooth rings by 2e-5 in all
    r_in, r_out = 0.05, 0.05 + D - 2e-5
    pos = np.array([[0.05 + A - 1e-5, 0.0]])
    st = ps.state(pos, np.array([A]), walls(r_in, r_out), k_n=350.0, d_small=D)
    assert st["contacts_inner"] == 1 and st["contacts_outer"] == 1
    assert st["load_inner"] == pytest.approx(350.0 * 1e-5 / (2 * np.pi * r_in), rel=1e-6)
    assert st["load_outer"] == pytest.approx(350.0 * 1e-5 / (2 * np.pi * r_out), rel=1e-6)
    assert st["Z"] == 2.0 and st["load_fraction"] == 1.0


def test_bump_contact_follows_the_ring_angle():
    b, r_in = 0.001, 0.05
    w = walls(r_in, bumps_in=[0.0], b=b)
    # a disk outside the ring, touching the bump at angle 0 with overlap 1e-5, clear of the ring
    pos = np.array([[r_in + A + b - 1e-5, 0.0]])
    at_rest = ps.state(pos, np.array([A]), w, k_n=350.0, d_small=D)
    assert at_rest["contacts_inner"] == 1
    assert at_rest["load_inner"] == pytest.approx(350.0 * 1e-5 / (2 * np.pi * r_in), rel=1e-6)
    turned = ps.state(pos, np.array([A]), w, k_n=350.0, d_small=D, ring_angles=(0.5, 0.0))
    assert turned["contacts_inner"] == 0


def test_bump_offset_moves_the_bump():
    b, r_in = 0.001, 0.05
    pos = np.array([[r_in + A + b - 1e-5, 0.0]])
    proud = ps.state(pos, np.array([A]), walls(r_in, bumps_in=[0.0], b=b, offset=b), k_n=350.0, d_small=D)
    assert proud["contacts_inner"] == 1
    # the bump now sits 1 mm further out: overlap 1e-5 + 1e-3
    assert proud["load_inner"] == pytest.approx(350.0 * (1e-5 + b) / (2 * np.pi * r_in), rel=1e-6)
