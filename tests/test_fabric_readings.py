"""The three readings of Fig. 20 (shearcell_analysis.fabric.reading_histograms) on contacts whose
angles are known: a disk whose single contact alternates between 90 and 30 degrees has a
time-mean tensor with its axis at 60 degrees, while its snapshot axes and its contact normals
sit at 90 and 30."""
import numpy as np
import pytest

from shearcell_analysis import fabric
from shearcell_analysis.contract import PARTNER_KINDS, Contacts

R_IN, D = 0.1, 0.01


def unit(deg_from_radial, at):
    """Unit vector at angle deg (counter-clockwise from the radial direction at position at)."""
    er = at / np.hypot(*at)
    et = np.array([-er[1], er[0]])
    a = np.radians(deg_from_radial)
    return np.cos(a) * er + np.sin(a) * et


def alternating_run(angles, fn=None):
    """Disk 0 at r = 0.5 (on the +y axis) touching disk 1 along `angles[k]` in snapshot k; disk 1
    sits where that contact puts it."""
    T = len(angles)
    p0 = np.array([0.0, R_IN + 0.5 * D])
    pos = np.zeros((T, 2, 2))
    normals = []
    for k, a in enumerate(angles):
        n = unit(a, p0)
        pos[k, 0] = p0
        pos[k, 1] = p0 + D * n
        normals.append(n)
    c = Contacts(offset=np.arange(T + 1), i=np.zeros(T, int), kind=np.zeros(T, np.int8),
                 j=np.ones(T, int), normal=np.array(normals), fn=np.asarray(fn if fn is not None else np.ones(T), float),
                 ft=np.zeros(T), kinds=PARTNER_KINDS)
    return pos, c


def peak(edges, hist):
    centres = 0.5 * (edges[1:] + edges[:-1])
    return sorted(centres[np.argsort(hist)[::-1][:2]])


def test_time_mean_axis_lies_between_the_two_contact_directions():
    pos, c = alternating_run([90.0, 30.0] * 10)
    edges, hist, n = fabric.reading_histograms(pos, np.arange(20), c, R_IN, D, [[0, 5]], 36, "time_mean_tensor")
    # two disks, both with the same alternating contact: one angle each, at 60 degrees
    assert n[0] == 2
    centres = 0.5 * (edges[1:] + edges[:-1])
    # disk 1 sits a bit farther out and sees the contact from a slightly rotated radial frame
    assert abs(centres[np.argmax(hist[0])] - 60.0) <= 10.0
    assert hist[0][np.abs(centres - 90) < 5].sum() == 0 and hist[0][np.abs(centres - 30) < 5].sum() == 0


@pytest.mark.parametrize("reading, ring", [("snapshot_axes", [0.45, 0.52]), ("contact_normals", [0.0, 2.0])])
def test_per_snapshot_readings_keep_both_directions(reading, ring):
    pos, c = alternating_run([90.0, 30.0] * 10)
    edges, hist, n = fabric.reading_histograms(pos, np.arange(20), c, R_IN, D, [ring], 36, reading)
    # snapshot axes: only disk 0 (r = 0.5) is in [0.45, 0.52), one sample per snapshot;
    # contact normals: every contact, its radial frame at the contact point (within 3 degrees)
    assert n[0] == 20
    got = peak(edges, hist[0])
    assert got == pytest.approx([27.5, 87.5])
    assert np.sum(hist[0] * np.diff(edges)) == pytest.approx(1.0)


def test_force_weight_moves_the_time_mean_axis_to_the_strong_contact():
    pos, c = alternating_run([90.0, 30.0] * 10, fn=[1.0, 9.0] * 10)
    edges, hist, _ = fabric.reading_histograms(pos, np.arange(20), c, R_IN, D, [[0.45, 0.52]], 36,
                                               "time_mean_tensor", weight="force")
    centres = 0.5 * (edges[1:] + edges[:-1])
    # tensor 1 e90 e90 + 9 e30 e30: its major axis is 32.9 degrees from radial (eigenvector)
    assert abs(centres[np.argmax(hist[0])] - 32.9) <= 2.5


def test_unknown_reading_is_refused():
    pos, c = alternating_run([90.0])
    with pytest.raises(ValueError, match="fabric reading"):
        fabric.reading_histograms(pos, [0], c, R_IN, D, [[0, 1]], 36, "bogus")
