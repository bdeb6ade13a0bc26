"""Quantity functions of paper_checks on synthetic inputs with known answers."""
import numpy as np
import pytest

import synthetic_results as synthetic
from paper_checks.values import NotComputable
from paper_checks.quantities import QUANTITIES
from paper_checks.quantities.packing import dominant_period
from paper_checks.quantities.stopping import speed_series, stopping_time
from paper_checks.quantities.table2 import derived_entry
from paper_checks.results import Results


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    return Results(synthetic.paper_world(tmp_path_factory.mktemp("world")))


def q(name, res, **args):
    return QUANTITIES[name](res, **args)


def test_stopping_time_is_v0_over_mu_g(tmp_path):
    synthetic.write_stop_run(tmp_path / "run.h5", v0=0.01, mu=2e-5)
    t, speed, _ = speed_series(Results(tmp_path), "run.h5")
    ts, err, decel = stopping_time(t, speed)
    assert ts == pytest.approx(0.01 / (2e-5 * 9.81), rel=1e-6)
    assert decel == pytest.approx(2e-5 * 9.81, rel=1e-6)
    ratio = q("stopping_time", Results(tmp_path), path="run.h5", against="analytic")
    assert ratio.value == pytest.approx(1.0, abs=1e-6)


def test_stopping_time_of_a_disk_that_never_slows(tmp_path):
    synthetic.write_stop_run(tmp_path / "run.h5", mu=0.0)
    with pytest.raises(NotComputable):
        q("stopping_time", Results(tmp_path), path="run.h5")


def test_derived_entry_finds_pairs_in_kernel_and_other_layouts():
    kernel = {"pairs": {"small-small": {"t_c": 1.0, "e_n": 0.3}, "small-wall": {"t_c": 2.0}}}
    assert derived_entry(kernel, "small-small")["t_c"] == 1.0
    listed = {"pairs": [{"species": [0, 1], "t_c": 5.0}, {"species": [0, 0], "t_c": 1.5}]}
    assert derived_entry(listed, "small-small")["t_c"] == 1.5
    with pytest.raises(NotComputable):
        derived_entry({"pairs": {"large-large": {"t_c": 1.0}}}, "small-small")


def test_table2_from_the_synthetic_reference(world):
    tc = synthetic.DERIVED["pairs"]["small-small"]["t_c"]
    assert tc == pytest.approx(2.445e-3, rel=1e-3)          # Table II: 2.4e-3 s
    assert q("derived_contact", world, key="t_c").value == pytest.approx(tc)
    assert q("time_step", world).value == pytest.approx(tc / 60)


def test_dominant_period_recovers_the_layer_spacing():
    x = np.arange(0.5, 6, 0.05)
    y = 0.8 - 0.01 * x + 0.04 * np.cos(2 * np.pi * x / 0.87)
    p, gain = dominant_period(x, y, np.arange(0.4, 2.5, 0.01))
    assert p == pytest.approx(0.87, abs=0.02) and gain > 0.9


def test_phi_period_explains_little_without_layering(tmp_path):
    res = Results(synthetic.paper_world(tmp_path, layered=False))
    # no layering: the residual is the smooth trend only, the best 'period' explains little
    m = q("phi_period", res, study="reference", r_range=[0.5, 6.0])
    assert m.details["variance_explained"] < 0.9


def test_block_drift_sees_a_drift(tmp_path):
    steady = Results(synthetic.paper_world(tmp_path / "a"))
    drifting = Results(synthetic.paper_world(tmp_path / "b", drift=0.05))
    m = q("block_drift", steady, study="reference", r_range=[0, 4])
    assert abs(m.value) + 2 * m.err < 0.1
    m = q("block_drift", drifting, study="reference", r_range=[0, 4])
    # 0.05 of v_t per block over 9 blocks, relative to the band's mean (which the drift raises)
    assert m.value == pytest.approx(m.details["slope_per_block"] * 9 / m.details["band_mean"])
    assert m.value > 0.1 + 2 * m.err


def test_corotation_of_a_solid_block(world):
    m = q("corotation", world, study="outer", r_range=[3.0, 30.0])
    assert m.value == pytest.approx(1.0, abs=0.02)
    with pytest.raises(NotComputable):  # the reference run's outer ring does not turn
        q("corotation", world, study="reference", r_range=[3.0, 30.0])


def test_fabric_asymmetry_follows_the_rotation_sense(world):
    ref = q("fabric_asymmetry", world, study="reference", ring=0, relative_to="rotation")
    rev = q("fabric_asymmetry", world, study="reversed", ring=0, relative_to="rotation")
    assert ref.value > 0 and rev.value > 0
    assert ref.details["literal"] * rev.details["literal"] < 0


def test_force_tail_fit_recovers_the_exponent(world):
    assert q("force_tail_fit", world, study="reference").value == pytest.approx(0.85, rel=1e-6)
    assert q("force_tail_attr", world, study="reference").value == pytest.approx(0.85)


def test_force_chain_extent(world):
    # synthetic chain: 10 strong contacts in a straight line of 11 disks
    assert q("force_chain_extent", world, study="reference").value == pytest.approx(10.0)


def test_pdf_moments_tell_exponential_from_gaussian(world):
    k = q("pdf_excess_kurtosis", world, study="reference", var="pdf_vt", r_pdf=[4, 10])
    assert k.value == pytest.approx(3.0, abs=0.3)


def test_selection_of_a_missing_parameter_value(world):
    with pytest.raises(NotComputable, match="not among"):
        q("vt_band", world, src={"study": "mu", "select": {"mu": 0.33}}, r_range=[0, 4])


def test_shear_transition_brackets_the_first_non_shearing_phi(world):
    m = q("shear_transition_phi", world, study="phi")
    assert m.value == pytest.approx((0.784 + 0.793) / 2) and m.err == pytest.approx(0.0045)



def test_a_flipped_tail_exponent_sign_is_refused_not_folded(tmp_path):
    """The contract stores tail_exponent < 0. A reduction that flipped the sign once passed
    force_tail_exponent_reduction through abs(); now the quantity refuses it."""
    from shearcell_analysis import contract
    root = synthetic.paper_world(tmp_path)
    assert q("force_tail_attr", Results(root), study="reference").value == pytest.approx(0.85)
    ds = contract.open_dataset(root / "studies" / "reference.nc")
    ds["force_pdf"].attrs["tail_exponent"] = 0.85
    contract.write_dataset(ds, root / "studies" / "reference.nc", "flip the sign")
    with pytest.raises(contract.ContractError, match="not negative"):
        q("force_tail_attr", Results(root), study="reference")


class _Profiles:
    """A results stand-in holding one reference profile of vt_rms."""
    def __init__(self, r, y):
        import xarray as xr
        self.da = xr.DataArray(y, dims="r", coords={"r": r})

    def var(self, study, name, select=None):
        return self.da


@pytest.mark.parametrize("profile, log_ratio, linear_ratio", [
    ("exponential", 1.0, "> 5"),        # one exponential: one log-slope, a steep-then-slow linear plot
    ("linear", "< 1", 1.0),             # a uniform decrease: equal linear slopes (steeper in log outside)
])
def test_rms_slope_ratio_reads_log_and_linear_plots(profile, log_ratio, linear_ratio):
    r = np.linspace(0.2, 20, 50)
    y = 0.3 * np.exp(-r / 3.0) if profile == "exponential" else 0.3 - 0.014 * r
    res = _Profiles(r, y)
    args = dict(src={"study": "reference"}, inner=[0.5, 4.0], outer=[6.0, 18.0])
    for scale, want in (("log", log_ratio), ("linear", linear_ratio)):
        got = q("rms_slope_ratio", res, scale=scale, **args).value
        if isinstance(want, str):
            assert (got > float(want[2:])) if want[0] == ">" else (got < float(want[2:])), (scale, got)
        else:
            assert got == pytest.approx(want, rel=1e-6), (scale, got)


def test_rms_slope_ratio_refuses_an_unknown_scale():
    res = _Profiles(np.linspace(0.2, 20, 50), np.linspace(0.3, 0.01, 50))
    with pytest.raises(ValueError, match="scale"):
        q("rms_slope_ratio", res, src={"study": "reference"}, inner=[0.5, 4], outer=[6, 18], scale="semilog")
