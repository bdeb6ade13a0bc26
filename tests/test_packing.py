"""phi(r) from exact disk-ring overlap areas."""
import numpy as np

from shearcell_analysis.packing import area_inside, ring_area_fraction


def test_area_inside_limits_and_half():
    a = 0.01
    assert np.isclose(area_inside(0.5, a, 1.0), np.pi * a**2)             # well inside
    assert area_inside(2.0, a, 1.0) == 0.0                                # outside
    # a disk centred on a large circle of radius R: just under half inside (curvature)
    half = area_inside(1.0, a, 1.0)
    assert 0.49 * np.pi * a**2 < half < 0.5 * np.pi * a**2
    assert np.isclose(area_inside(0.0, a, 0.5 * a), np.pi * (0.5 * a) ** 2)   # circle inside disk


def test_area_inside_matches_sampling():
    rng = np.random.default_rng(3)
    c, a, R = 0.1005, 0.004, 0.1
    pts = rng.uniform(-a, a, (400000, 2))
    pts = pts[np.hypot(pts[:, 0], pts[:, 1]) < a]
    frac = np.mean(np.hypot(pts[:, 0] + c, pts[:, 1]) < R)
    assert np.isclose(area_inside(c, a, R), frac * np.pi * a**2, rtol=0.01)


def test_uniform_random_packing_is_flat_at_its_known_value():
    """Disks (overlaps allowed) with centres uniform in area: phi = N pi a^2 / A inside."""
    rng = np.random.default_rng(1)
    r_in, r_out, a, n, snaps = 0.1, 0.2, 0.0037, 2000, 40
    u = rng.uniform(size=(snaps, n))
    rc = np.sqrt(r_in**2 + u * (r_out**2 - r_in**2))
    known = n * np.pi * a**2 / (np.pi * (r_out**2 - r_in**2))
    edges = np.linspace(r_in, r_out, 41)
    phi = ring_area_fraction(rc, np.full(n, a), edges)
    centre = 0.5 * (edges[1:] + edges[:-1])
    inner = (centre > r_in + 2 * a) & (centre < r_out - 2 * a)
    assert np.allclose(phi[inner], known, rtol=0.05)
    assert abs(phi[inner].mean() / known - 1) < 0.01
    # the area is conserved: summed over rings that hold every disk it is the disks' area
    wide = np.linspace(r_in - 2 * a, r_out + 2 * a, 57)
    phi_w = ring_area_fraction(rc, np.full(n, a), wide)
    ring_area = np.pi * (wide[1:] ** 2 - wide[:-1] ** 2)
    assert np.isclose((phi_w * ring_area).sum(), n * np.pi * a**2, rtol=1e-9)
