"""Claims 13-14: normal contact forces. p(f/<f>) has an exponential tail; strong contacts
line up into chains (Fig. 19)."""
from __future__ import annotations

import numpy as np

from shearcell_analysis.forces import tail_fit_log_bins

from . import quantity
from ..values import NotComputable, Scalar
from ..results import contract, geometry


@quantity("force_tail_fit")
def force_tail_fit(res, study, x_min=1.0, x_max=None, floor_decades=None, min_points=4):
    """Decay rate k of p(x) ~ exp(-k x): a straight line through ln p of the non-empty log bins
    with x_min <= x <= x_max (x_max None: to the last bin), optionally only those within
    floor_decades decades below the window's largest density (shearcell_analysis.forces.
    tail_fit_log_bins). Our own fit, independent of the reduction's `tail_exponent`."""
    da = res.var(study, "force_pdf")
    if da.ndim != 1:
        raise NotComputable(f"force_pdf has dims {da.dims}")
    x = np.asarray(da[da.dims[0]].values, float)
    k, err, n, x_last = tail_fit_log_bins(x, np.asarray(da.values, float), x_min, x_max, floor_decades, min_points)
    if not np.isfinite(k):
        raise NotComputable(f"{n} non-empty bins in the window from f/<f> = {x_min}: too few for a tail fit")
    return Scalar(k, err, {"points": n, "x_min": x_min, "x_max": x_last})


@quantity("force_tail_attr")
def force_tail_attr(res, study):
    """The reduction's fitted tail exponent as a positive decay rate k = -tail_exponent: the
    contract stores the exponent negative; a positive one is refused (contract.tail_decay_rate).
    A study with seeds has it as the variable force_tail_exponent (mean over seeds, with its
    standard error; docs/data-format.md §3)."""
    if "force_tail_exponent" in res.study(study):
        b = float(res.var(study, "force_tail_exponent"))
        e = float(res.var(study, "force_tail_exponent_err"))
        if not b < 0:
            raise NotComputable(f"{study}.nc: force_tail_exponent = {b} is not negative")
        return Scalar(-b, abs(e), {"stored": b})
    da = res.var(study, "force_pdf")
    k, e = contract.tail_decay_rate(da, f"{study}.nc force_pdf")
    return Scalar(k, e, {"stored": float(da.attrs["tail_exponent"])})


def _clusters(p0, p1, tol):
    """Union-find over segment endpoints, merged when closer than tol (shared disk centres)."""
    pts = np.vstack([p0, p1])
    keys = np.round(pts / tol).astype(np.int64)
    _, node = np.unique(keys, axis=0, return_inverse=True)
    node = node.reshape(-1)
    m = len(p0)
    parent = list(range(node.max() + 1))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for a, b in zip(node[:m], node[m:]):
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[ra] = rb
    roots = np.array([find(i) for i in node])
    return pts, roots


def max_distance(pts):
    """Largest distance between two points: the farthest pair lies on the convex hull."""
    if len(pts) > 3:
        try:
            from scipy.spatial import ConvexHull
            pts = pts[ConvexHull(pts).vertices]
        except Exception:  # collinear or degenerate: all points are on the 'hull'
            pass
    diff = pts[:, None, :] - pts[None, :, :]
    return float(np.sqrt((diff ** 2).sum(-1)).max())


@quantity("force_chain_extent")
def force_chain_extent(res, study, strong=1.0):
    """Extent (in d_small) of the largest connected set of contacts with fn > strong * <fn>:
    a chain of strong forces spans several diameters, a random scatter of them does not."""
    ds = res.study(study)
    names = ["chain_x0", "chain_y0", "chain_x1", "chain_y1", "chain_fn"]
    missing = [n for n in names if n not in ds]
    if missing:
        raise NotComputable(f"{study}.nc lacks {missing}")
    ds = {n: res.var(study, n) for n in names}     # read through res: one seed's snapshot
    fn = np.asarray(ds["chain_fn"].values, float)
    if fn.size == 0 or not np.any(fn > 0):
        raise NotComputable("no contact forces in the snapshot")
    d = geometry(res.attrs_json(study, "config"))["d_small"]
    s = fn > strong * fn.mean()
    p0 = np.column_stack([ds["chain_x0"].values[s], ds["chain_y0"].values[s]])
    p1 = np.column_stack([ds["chain_x1"].values[s], ds["chain_y1"].values[s]])
    pts, roots = _clusters(p0, p1, 0.05 * d)
    labels, counts = np.unique(roots, return_counts=True)
    big = pts[roots == labels[np.argmax(counts)]]
    extent = max_distance(big) / d
    return Scalar(extent, 0.0, {"strong_contacts": int(s.sum()), "largest_cluster_endpoints": int(counts.max())})
