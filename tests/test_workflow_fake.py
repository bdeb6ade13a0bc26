"""The smoke DAG through reduce, studies and figures, with tests/fake_kernel.py as the kernel.

Seconds instead of minutes, and independent of the kernel: the real thing is test_workflow_smoke.
"""
import xarray as xr
from conftest import snakemake

TARGETS = ["results/figures/fig05.png", "results/figures/fig09.png", "results/figures/fig15.png",
           "results/figures/fig20.png", "results/figures/fig21.png"]


def test_fake_kernel_workflow(workdir):
    res = snakemake([*TARGETS, "--cores", "2", "--configfile", "config/smoke.yaml",
                     "--config", "kernel_bin=tests/fake_kernel.py"], workdir, timeout=900)
    assert res.returncode == 0, res.stderr[-4000:]
    for t in TARGETS:
        assert (workdir / t).stat().st_size > 1000
        assert (workdir / t.replace(".png", ".pdf")).read_bytes()[:4] == b"%PDF"
    mu = xr.open_dataset(workdir / "results/studies/mu.nc", engine="h5netcdf")
    assert mu["vt_mean"].dims == ("mu", "r") and mu.sizes["mu"] == 4
    assert mu["mu"].attrs["units"] == "1" and mu.attrs["source"]
    phi = xr.open_dataset(workdir / "results/studies/phi.nc", engine="h5netcdf")
    assert "phi_r" in phi and phi.sizes["phi"] == 5
    ref = xr.open_dataset(workdir / "results/studies/reference.nc", engine="h5netcdf")
    for v in ("force_pdf", "fabric_angle_hist", "snap_normal_stress", "chain_fn", "scene_x0", "vt_block"):
        assert v in ref, v
    # every simulation's log holds the kernel's stderr
    logs = list((workdir / "logs/simulate").glob("*.log"))
    assert logs and all("fake kernel" in p.read_text() for p in logs)
