"""Fabric tensor on a hexagonal patch and stress of a pressed pair."""
import numpy as np

from shearcell_analysis.fabric import angle_histograms, major_axis_angle, mean_fabric
from shearcell_analysis.contract import Contacts
from shearcell_analysis.stress import disk_stress, normal_stress


def contacts_from_pairs(i, j, normal, fn=None, ft=None, kind=None):
    m = len(i)
    return Contacts(offset=np.array([0, m]), i=np.asarray(i), kind=np.zeros(m, np.int8) if kind is None else kind,
                    j=np.asarray(j), normal=np.asarray(normal, float),
                    fn=np.ones(m) if fn is None else np.asarray(fn, float),
                    ft=np.zeros(m) if ft is None else np.asarray(ft, float))


def hex_patch(centre, spacing):
    """A disk at centre and its 6 neighbours; contacts listed once per pair."""
    th = np.arange(6) * np.pi / 3
    pos = np.vstack([centre, centre + spacing * np.column_stack([np.cos(th), np.sin(th)])])
    n = np.column_stack([np.cos(th), np.sin(th)])
    return pos, contacts_from_pairs(np.zeros(6, int), np.arange(1, 7), n)


def test_hexagonal_patch_is_isotropic():
    pos, c = hex_patch(np.array([0.15, 0.02]), 0.0075)
    F = mean_fabric(pos[None], [0], c)
    # centre disk: sum of n (x) n over 6 hexagonal directions = 3 I in any frame
    assert np.allclose(F[:, 0], [3, 0, 3])
    # each outer disk has one contact, pointing at the centre: trace 1
    assert np.allclose(F[0, 1:] + F[2, 1:], 1)


def test_tangential_chain_is_at_90_degrees_and_radial_at_0():
    # disks on the +x axis: radial is x; a contact along y is tangential
    pos = np.array([[0.15, 0.0], [0.15, 0.0075], [0.1575, 0.0]])
    tangential = major_axis_angle(mean_fabric(pos[None], [0], contacts_from_pairs([0], [1], [[0, 1]])))
    radial = major_axis_angle(mean_fabric(pos[None], [0], contacts_from_pairs([0], [2], [[1, 0]])))
    assert np.isclose(tangential[0], 90) and np.isclose(radial[0], 0)
    # the partner's angle is taken in its own frame: disk 1 sits 2.86 deg round the cell
    assert np.isclose(tangential[1], 90 - np.degrees(np.arctan2(0.0075, 0.15)))
    # a contact tilted +30 deg counter-clockwise from radial gives +30
    t = np.radians(30)
    c2 = contacts_from_pairs([0], [1], [[np.cos(t), np.sin(t)]])
    assert np.isclose(major_axis_angle(mean_fabric(pos[None], [0], c2))[0], 30)


def test_angle_histogram_is_a_density():
    rng = np.random.default_rng(0)
    ang = rng.uniform(-90, 90, 5000)
    r = rng.uniform(0, 20, 5000)
    edges, hist, counts = angle_histograms(ang, r, [[0, 6.6], [6.6, 13.2], [13.2, 20]], 36)
    assert np.allclose((hist * np.diff(edges)).sum(axis=1), 1)
    assert counts.sum() == 5000


def test_pressed_pair_stress():
    """Two disks pressed with force f along x: sigma_xx = -a f / (pi a^2) each, -tr/2 = f / (2 pi a)."""
    a, f = 0.004, 0.5
    pos = np.array([[0.15, 0.0], [0.15 + 2 * a, 0.0]])
    c = contacts_from_pairs([0], [1], [[1, 0]], fn=[f])
    sig = disk_stress(pos, np.array([a, a]), c, slice(0, 1))
    assert np.allclose(sig[:, 0, 0], -f / (np.pi * a))
    assert np.allclose(sig[:, 1, 1], 0) and np.allclose(sig[:, 0, 1], 0)
    assert np.allclose(normal_stress(sig), f / (2 * np.pi * a))
