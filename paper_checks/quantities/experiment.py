"""Comparisons with the experiment: digitised profiles (none exist yet), the bimodal p(v_t) next
to the wheel, and the packing fraction below which the cell stops shearing."""
from __future__ import annotations

import numpy as np

from . import quantity
from .bands import band_value, source_profile
from .fluctuations import pdf_at
from .. import experiment_data as experiment
from ..values import NotComputable, Profile, Scalar


@quantity("experiment_profile_distance")
def experiment_profile_distance(res, src, figure, var="vt_mean"):
    x, y, err = source_profile(res, src, var, "vt_mean_err" if var == "vt_mean" else None)
    rows = experiment.curve(var, figure)
    if not rows:
        raise NotComputable(f"no digitised experimental {var} for Fig. {figure} "
                            "(paper_checks/data/README.md)")
    chi, n = experiment.compare_profile(x, y, err, rows)
    return Scalar(chi, 0.0, {"points": n})


@quantity("pdf_curve")
def pdf_curve(res, study, var, r_pdf, select=None):
    p = pdf_at(res, study, var, r_pdf, select)
    c = np.asarray(p[p.dims[0]].values, float)
    err = None
    if f"{var}_err" in res.study(study):
        err = np.nan_to_num(np.asarray(pdf_at(res, study, f"{var}_err", r_pdf, select).values, float))
    return Profile(c, np.nan_to_num(np.asarray(p.values, float)), err)


@quantity("shear_transition_phi")
def shear_transition_phi(res, study="phi", r_range=(0.0, 1.0), at=None, threshold=0.1, reference=None, top=0.811):
    """Packing fraction (the study's phi axis) halfway between the densest run that does not
    shear and the loosest run above it that does, among the runs at phi <= top (the jammed side
    above is another transition). A run shears when its v_t in the band r_range (or at r = at)
    is at least `threshold`: of the wall speed, or, with reference = phi_ref, times that of the
    run at phi_ref. The error is half the gap between the two (a grid's resolution)."""
    dim = res.param_dim(study)
    phis = sorted(res.param_values(study))
    level = lambda p: band_value(res, {"study": study, "select": {dim: p}}, None if at is not None else r_range, at)[0]
    bar = threshold
    if reference is not None:
        ref = level(reference)
        if ref <= 0:
            raise NotComputable(f"reference run at phi = {reference} does not move")
        bar = threshold * ref
    shears = {p: level(p) >= bar for p in phis}
    below = [p for p in phis if p <= top + 1e-9]
    for lo, hi in zip(below[::-1][1:], below[::-1]):
        if shears[hi] and not shears[lo]:
            return Scalar(0.5 * (lo + hi), 0.5 * (hi - lo), {"shears": {str(k): v for k, v in shears.items()}},
                          resolution=True)
    raise NotComputable(f"no run below phi = {top} that stops shearing: "
                        f"{ {str(k): v for k, v in shears.items()} }")
