"""shearcell_analysis.contract, the one reader of docs/data-format.md: partner kinds from the
file, the result checksum, the study parameter dim, the NetCDF writer, the stored signs."""
import hashlib
import subprocess
import sys

import h5py
import numpy as np
import pytest
import xarray as xr
from conftest import ROOT
from synthetic import base_config, write_run

from shearcell_analysis import contract
from shearcell_analysis.contract import ChecksumError, ContractError


def small_run(path, contacts=True, partner_kinds=contract.PARTNER_KINDS, kinds=(0, 1)):
    cfg = base_config()
    pos = np.array([[[0.12, 0.0], [0.13, 0.0]]] * 2)
    vel = np.zeros_like(pos)
    cts = None
    if contacts:
        cts = [{"i": [0, 0], "kind": list(kinds), "j": [1, 0], "normal": [[1, 0], [-1, 0]],
                "fn": [1.0, 2.0], "ft": [0.0, 0.0]}] * 2
    write_run(path, [0.0, 0.1], pos, vel, np.zeros((2, 2)), np.full(2, 3.71e-3), [0, 0], cfg,
              contacts=cts, partner_kinds=partner_kinds)
    return path


def test_partner_kinds_come_from_the_file(tmp_path):
    run = contract.read_run(small_run(tmp_path / "a.h5"))
    c = run.contacts
    assert c.kinds == contract.PARTNER_KINDS
    assert c.is_kind("disk").tolist() == [True, False] * 2
    assert c.is_kind("inner_wall").tolist() == [False, True] * 2
    # a file that numbers the kinds otherwise is read by its names, not by position
    other = ("inner_wall", "disk", "outer_wall", "inner_bump", "outer_bump")
    run = contract.read_run(small_run(tmp_path / "b.h5", partner_kinds=other, kinds=(1, 0)))
    assert run.contacts.is_kind("disk").tolist() == [True, False] * 2
    with pytest.raises(ValueError, match="not a partner kind"):
        run.contacts.is_kind("inner_ring")       # a misspelt name is a programming error


def test_names_outside_the_contract_are_refused(tmp_path):
    spaced = ("disk", "inner ring", "outer ring", "inner bump", "outer bump")
    with pytest.raises(ContractError, match="'inner ring'"):
        contract.read_run(small_run(tmp_path / "old.h5", partner_kinds=spaced))
    with pytest.raises(ContractError, match="'obstacle'"):
        contract.read_run(small_run(tmp_path / "bad.h5", partner_kinds=("disk", "obstacle")))


def test_missing_partner_kinds_is_refused(tmp_path):
    path = small_run(tmp_path / "a.h5")
    with h5py.File(path, "a") as f:
        del f["contacts"].attrs["partner_kinds"]
    with pytest.raises(ContractError, match="partner_kinds"):
        contract.read_run(path, verify=False)


def test_sealed_file_verifies_and_every_damage_is_found(tmp_path):
    path = small_run(tmp_path / "run.h5")
    contract.verify_result(path)
    data = path.read_bytes()
    head = data[:contract.USERBLOCK].rstrip(b"\0").decode()
    body = data[contract.USERBLOCK:]
    assert head == f"shearcell-result 1\nsha256 {hashlib.sha256(body).hexdigest()}\nbytes {len(body)}\n"
    rng = np.random.default_rng(1)
    for k, pos in enumerate(rng.integers(0, len(data), 40).tolist() + [5, 30, 600, len(data) - 1]):
        bad = bytearray(data)
        bad[pos] ^= 0x01
        p = tmp_path / f"flip{k}.h5"
        p.write_bytes(bytes(bad))
        with pytest.raises(ChecksumError, match=str(p)):
            contract.read_run(p)
    for cut in (100, contract.USERBLOCK, len(data) - 1):
        p = tmp_path / f"cut{cut}.h5"
        p.write_bytes(data[:cut])
        with pytest.raises(ChecksumError, match="truncated|bytes after the header"):
            contract.verify_result(p)
    p = tmp_path / "longer.h5"
    p.write_bytes(data + b"\0")
    with pytest.raises(ChecksumError, match="extended"):
        contract.verify_result(p)


def test_an_unsealed_or_stripped_file_is_refused_by_every_reader(tmp_path):
    """No unsealed fallback: a file without the userblock (never sealed, or its seal stripped)
    is refused by the checksum, the run readers and the NetCDF reader alike."""
    path = tmp_path / "plain.h5"
    with h5py.File(path, "w") as f:
        f["x"] = 1
    assert contract.checksum_problem(path).startswith("no checksum")
    with pytest.raises(ChecksumError, match="no checksum"):
        contract.verify_result(path)
    stripped = tmp_path / "stripped.h5"
    stripped.write_bytes(small_run(tmp_path / "run.h5").read_bytes()[contract.USERBLOCK:])
    for read in (contract.read_run, contract.read_parameters, contract.read_velocities, contract.RunFrames):
        with pytest.raises(ChecksumError, match="no checksum"):
            read(stripped)


def test_netcdf_files_are_sealed_and_checked_where_read(tmp_path):
    import xarray as xr
    ds = xr.Dataset({"v": ("r", np.arange(100.0))}, attrs={"source": "test"})
    path = tmp_path / "reduced.nc"
    contract.write_dataset(ds, path, "test")
    contract.verify_result(path)
    assert contract.open_dataset(path)["v"].values.tolist() == list(np.arange(100.0))
    data = path.read_bytes()
    # a flipped bit anywhere after the seal, the seal stripped, the file cut short: each refused
    for k, pos in enumerate(list(range(contract.USERBLOCK + 3, len(data), max(1, len(data) // 25))) + [len(data) - 1]):
        bad = bytearray(data)
        bad[pos] ^= 0x04
        p = tmp_path / f"flip{k}.nc"
        p.write_bytes(bytes(bad))
        with pytest.raises(ChecksumError, match=str(p)):
            contract.open_dataset(p)
    for name, body in (("stripped", data[contract.USERBLOCK:]), ("cut", data[:-7])):
        p = tmp_path / f"{name}.nc"
        p.write_bytes(body)
        with pytest.raises(ChecksumError):
            contract.open_dataset(p)
    # equal content, equal bytes (the seal is part of them)
    again = tmp_path / "again.nc"
    contract.write_dataset(ds, again, "test")
    assert again.read_bytes() == data


@pytest.mark.skipif(not (ROOT / "build/bin/shearcell").exists(), reason="kernel not built")
def test_kernel_verify_agrees_with_the_python_check(tmp_path):
    """`shearcell verify` (docs/data-format.md section 1) and contract.verify_result read the
    same header: a file sealed here passes there, a flipped byte fails both."""
    kernel = ROOT / "build/bin/shearcell"
    if "verify" not in subprocess.run([str(kernel), "--help"], capture_output=True, text=True).stdout:
        pytest.skip("this kernel has no `verify` command yet")
    path = small_run(tmp_path / "run.h5")
    assert subprocess.run([str(kernel), "verify", str(path)], capture_output=True).returncode == 0
    data = bytearray(path.read_bytes())
    data[-10] ^= 0x40
    path.write_bytes(bytes(data))
    assert subprocess.run([str(kernel), "verify", str(path)], capture_output=True).returncode == 4


def phased_run(path, phases, shear_start):
    """small_run's two snapshots (0 and 0.1 s after shear_start) with the given phase list."""
    pos = np.array([[[0.12, 0.0], [0.13, 0.0]]] * 2)
    write_run(path, [0.0, 0.1], pos, np.zeros_like(pos), np.zeros((2, 2)), np.full(2, 3.71e-3), [0, 0], base_config(),
              shear_start=shear_start, phases=phases)
    return path


def test_shear_starts_at_the_phase_named_shear(tmp_path):
    """The start of shear is the phase named contract.SHEAR, wherever it stands in the list,
    and the times count from it; the phases come back in the file's order."""
    phases = [("fill", 0.0, 2.0), ("stirring", 2.0, 3.5), (contract.SHEAR, 3.5, 3.6), ("rest", 3.6, 4.0)]
    run = contract.read_run(phased_run(tmp_path / "a.h5", phases, shear_start=3.5))
    assert run.measured_start == 3.5 and run.measured == contract.SHEAR
    assert np.allclose(run.time, [0.0, 0.1])
    assert [(p.name, p.start, p.end) for p in run.phases] == phases
    assert run.phase("stirring") == contract.Phase("stirring", 2.0, 3.5)
    # the couette scene's list, as synthetic files and the kernel write it
    run = contract.read_run(phased_run(tmp_path / "b.h5", None, shear_start=5.0))
    assert [p.name for p in run.phases] == ["compression", "relaxation", "shear"]
    assert run.measured_start == run.phase("shear").start == run.phase("relaxation").end == 5.0


def test_times_count_from_the_phase_the_file_names_measured(tmp_path):
    """A scene that does not shear names its measured phase (/scene/phases@measured); the times
    and observables count from its start, and a name that is not a phase is refused."""
    path = phased_run(tmp_path / "a.h5", [("heating", 0.0, 2.0), ("cooling", 2.0, 4.0)], shear_start=2.0)
    with h5py.File(path, "a") as f:
        f[contract.PHASES].attrs[contract.PHASE_MEASURED] = "cooling"
    run = contract.read_run(path, verify=False)
    assert run.measured == "cooling" and run.measured_start == 2.0
    assert np.allclose(run.time, [0.0, 0.1])
    with h5py.File(path, "a") as f:
        f[contract.PHASES].attrs[contract.PHASE_MEASURED] = "settling"
    with pytest.raises(ContractError, match=r"no phase 'settling' \(its phases: \['heating', 'cooling'\]\)"):
        contract.read_run(path, verify=False)


def test_a_file_without_a_shear_phase_is_refused(tmp_path):
    path = phased_run(tmp_path / "a.h5", [("compression", 0.0, 4.0), ("relaxation", 4.0, 5.0),
                                          ("stirring", 5.0, 6.0)], shear_start=5.0)
    with pytest.raises(ContractError, match=r"no phase 'shear' \(its phases: \['compression', 'relaxation', 'stirring'\]\)"):
        contract.read_run(path)
    with h5py.File(path, "a") as f:      # a name listed without its group
        f[contract.PHASES].attrs[contract.PHASE_NAMES] = ["compression", "relaxation", "shear"]
    with pytest.raises(ContractError, match="/scene/phases/shear is missing"):
        contract.read_run(path, verify=False)
    with h5py.File(path, "a") as f:
        del f[contract.PHASES]
    with pytest.raises(ContractError, match="no /scene/phases"):
        contract.read_run(path, verify=False)


def test_attribute_only_phases_read_as_the_couette_three(tmp_path):
    """A /scene/phases with the attributes compression_start, compression_end, relaxation_end
    (and no names): shear starts at relaxation_end and lasts protocol.shear_time."""
    path = phased_run(tmp_path / "a.h5", None, shear_start=5.0)
    with h5py.File(path, "a") as f:
        del f[contract.PHASES]
        g = f.create_group(contract.PHASES)
        g.attrs["compression_start"], g.attrs["compression_end"] = 0.0, 3.0
        g.attrs["relaxation_end"] = g.attrs["shear_start"] = 5.0
        f[contract.PARAMETERS].attrs["config"] = '{"protocol": {"shear_time": 2.0}, ' + \
            f[contract.PARAMETERS].attrs["config"][1:]
    run = contract.read_run(path, verify=False)
    assert run.measured_start == 5.0 and np.allclose(run.time, [0.0, 0.1])
    assert [(p.name, p.start, p.end) for p in run.phases] == [("compression", 0.0, 3.0), ("relaxation", 3.0, 5.0),
                                                              ("shear", 5.0, 7.0)]


@pytest.mark.skipif(not (ROOT / "build/bin/shearcell").exists(), reason="kernel not built")
def test_kernel_run_file_phases_read_by_name(tmp_path):
    """A run file the kernel writes (examples/two_disks.json, the particles scene): one phase,
    shear, from 0 to protocol.shear_time; the times of the snapshots count from it."""
    out = tmp_path / "two.h5"
    subprocess.run([str(ROOT / "build/bin/shearcell"), "run", str(ROOT / "examples/two_disks.json"), "-o", str(out),
                    "--quiet"], check=True, capture_output=True)
    run = contract.read_run(out)
    assert [(p.name, p.start) for p in run.phases] == [("shear", 0.0)]
    assert run.phases[0].end == pytest.approx(run.config["protocol"]["shear_time"])
    assert run.measured_start == 0.0 and run.time[0] == 0.0


def study(dim, values, name="friction"):
    ds = xr.Dataset({"vt_mean": ((dim, "r"), np.ones((len(values), 3)))},
                    coords={dim: values, "r": [0.0, 1.0, 2.0]})
    ds.attrs.update(study=name, **{contract.PARAMETER_DIM_ATTR: dim})
    return ds


def test_parameter_dim_is_the_attribute_not_the_study_name():
    assert contract.parameter_dim(study("mu", [0.2, 1.0])) == "mu"
    single = xr.Dataset(attrs={"study": "mu", contract.PARAMETER_DIM_ATTR: ""})
    assert contract.parameter_dim(single) is None
    with pytest.raises(ContractError, match="parameter_dim"):
        contract.parameter_dim(xr.Dataset({"x": ("mu", [1.0])}, attrs={"study": "mu"}))
    with pytest.raises(ContractError, match="'phi' is not a dim"):
        contract.parameter_dim(xr.Dataset(attrs={"study": "x", contract.PARAMETER_DIM_ATTR: "phi"}))


def test_figures_param_dim_reads_the_attribute():
    """figures/_common.py once took the study name as the dim: a study 'friction' over mu was
    plotted as one run."""
    sys.path.insert(0, str(ROOT / "figures"))
    import _common
    assert _common.param_dim(study("mu", [0.2, 1.0])) == "mu"


def test_write_dataset_is_reproducible_compressed_atomic_with_history(tmp_path):
    ds = xr.Dataset({"a": ("x", np.linspace(0, 1, 5000)), "s": ("y", np.array(["ab", "c"], dtype=object))},
                    attrs={"source": "abc123"})
    contract.write_dataset(ds, tmp_path / "one.nc", "make it")
    contract.write_dataset(ds, tmp_path / "two.nc", "make it")
    assert (tmp_path / "one.nc").read_bytes() == (tmp_path / "two.nc").read_bytes()
    assert not list(tmp_path.glob("*.partial"))
    back = contract.open_dataset(tmp_path / "one.nc")
    assert back.attrs["history"] == "shearcell abc123: make it"
    assert np.array_equal(back["a"].values, ds["a"].values) and list(back["s"].values) == ["ab", "c"]
    with h5py.File(tmp_path / "one.nc") as f:
        assert f["a"].compression == "gzip"
    # a file made from another appends its line (CF: history is an audit trail)
    contract.write_dataset(back, tmp_path / "three.nc", "study of it")
    assert contract.open_dataset(tmp_path / "three.nc").attrs["history"].splitlines() == [
        "shearcell abc123: make it", "shearcell abc123: study of it"]


def test_tail_exponent_sign_is_the_contract():
    da = xr.DataArray([1.0], attrs={"tail_exponent": -0.8, "tail_exponent_err": 0.02})
    assert contract.tail_decay_rate(da) == (0.8, 0.02)
    da.attrs["tail_exponent"] = 0.8
    with pytest.raises(ContractError, match="not negative"):
        contract.tail_decay_rate(da)


def test_geometry_and_drive():
    g = contract.Geometry.from_config(base_config(omega_in=0.0, omega_out=0.2))
    assert g.drive == ("outer", pytest.approx(0.2 * 0.2524))
    assert g.gap == pytest.approx((0.2524 - 0.1032) / 7.42e-3)
    with pytest.raises(ContractError, match="geometry key"):
        contract.Geometry.from_config({"walls": {}}, "x.nc")


def test_no_other_module_opens_contract_files():
    """The one-reader rule: h5py.File, xr.open_dataset/load_dataset and .to_netcdf appear only in
    the contract package (tests may build files by hand to test the reader itself)."""
    allowed = {f"shearcell_analysis/contract/{p.name}" for p in (ROOT / "shearcell_analysis/contract").glob("*.py")}
    offenders = []
    for folder in ("shearcell_analysis", "figures", "paper_checks", "workflow"):
        for path in (ROOT / folder).rglob("*.py"):
            text = path.read_text()
            rel = str(path.relative_to(ROOT))
            if rel in allowed:
                continue
            for needle in ("h5py.File", "import h5py", "xr.open_dataset", "xr.load_dataset", "open_mfdataset",
                           ".to_netcdf("):
                if needle in text:
                    offenders.append((rel, needle))
    assert offenders == []
    # and no reader compares a partner kind with a bare integer
    for folder in ("shearcell_analysis", "paper_checks"):
        for path in (ROOT / folder).rglob("*.py"):
            assert "kind == 0" not in path.read_text() and "kind] == 0" not in path.read_text(), path


def test_read_parameters(tmp_path):
    path = small_run(tmp_path / "run.h5")
    config, derived = contract.read_parameters(path)
    assert config == base_config() and "t_c" in derived


def test_write_dataset_bytes_do_not_follow_the_order_variables_were_built_in(tmp_path):
    """A study combined in another process (another hash seed, another set order) built its
    variables in another order; the file must still be the same bytes (a resumed workflow
    compares equal to an uninterrupted one)."""
    r = np.linspace(0, 1, 64)
    parts = {f"v{i}": ("r", np.sin(r * i)) for i in range(6)}
    a = xr.Dataset(dict(parts), coords={"r": r})
    b = xr.Dataset(dict(reversed(list(parts.items()))), coords={"r": r})
    assert list(a.data_vars) != list(b.data_vars)
    contract.write_dataset(a, tmp_path / "a.nc", "test")
    contract.write_dataset(b, tmp_path / "b.nc", "test")
    assert (tmp_path / "a.nc").read_bytes() == (tmp_path / "b.nc").read_bytes()
