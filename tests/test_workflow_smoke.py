"""The whole smoke workflow from a fresh copy: builds the kernel, runs every study, draws every
figure, the checks and the results page. Needs cmake and the kernel's build dependencies;
skipped (with the build log's tail as the reason) only when the kernel cannot be built.
Run alone with `-m smoke`; deselect with `-m "not smoke"`."""
import re
import shutil
import time

import matplotlib.image as mpimg
import pytest
import xarray as xr
from conftest import snakemake

pytestmark = pytest.mark.smoke


def test_smoke_workflow_end_to_end(workdir):
    if shutil.which("cmake") is None:
        pytest.skip("cmake not installed: build/bin/shearcell cannot be built (run ./install.sh)")
    t0 = time.time()
    res = snakemake(["all", "--cores", "2", "--configfile", "config/smoke.yaml"], workdir, timeout=1800)
    wall = time.time() - t0
    build_log = workdir / "logs/build/kernel.log"
    if res.returncode != 0 and not (workdir / "build/bin/shearcell").exists():
        tail = build_log.read_text()[-1500:] if build_log.exists() else res.stderr[-1500:]
        pytest.skip(f"the kernel could not be built:\n{tail}")
    assert res.returncode == 0, res.stderr[-6000:]
    print(f"smoke workflow (all, incl. kernel build): {wall:.0f} s")
    for n in range(1, 22):
        png, pdf = workdir / f"results/figures/fig{n:02d}.png", workdir / f"results/figures/fig{n:02d}.pdf"
        img = mpimg.imread(png)
        assert img.shape[0] > 100 and img.shape[1] > 100, png
        assert pdf.read_bytes()[:4] == b"%PDF" and pdf.stat().st_size > 1000, pdf
    for nc in (workdir / "results/studies").glob("*.nc"):
        xr.open_dataset(nc, engine="h5netcdf").close()
    page = (workdir / "results/index.md").read_text()
    assert page.count("![Fig.") == 21 and "Paper checks" in page
    # the smoke config's mu and reference studies have 2 seeds: each point combines them
    mu = xr.open_dataset(workdir / "results/studies/mu.nc", engine="h5netcdf")
    assert mu["seed_count"].values.tolist() == [2, 2, 2, 2] and mu["vt_mean_by_seed"].sizes["seed"] == 2
    mu.close()
    # one more mu: exactly one new point (its 2 seeds), and only Fig. 5 is redrawn
    (workdir / "more.yaml").write_text("studies:\n  mu:\n    parameter:\n      values: [1.0, 0.44, 0.2, 0.05, 0.6]\n")
    dry = snakemake(["figures", "-n", "--cores", "2", "--configfile", "config/smoke.yaml", "more.yaml"], workdir)
    stats = dict(re.findall(r"^(\w+)\s+(\d+)\s+\d+\s+\d+\s*$", dry.stdout, re.M))
    assert stats.get("simulate") == "2" and stats.get("figure") == "1", dry.stdout[-3000:]
    assert set(re.findall(r"wildcards: n=(\d\d)", dry.stdout)) == {"05"}
