"""The XDMF sidecars (workflow/scripts/xdmf.py) opened by Debian's ParaView (pvbatch, offscreen):
every reader sees the run's disks as points, its snapshots as time steps, and, at the steps
looked at, exactly the positions, velocities, spins, radii and species of run.h5."""
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
sys.path.insert(0, str(Path(__file__).resolve().parent))
import synthetic  # noqa: E402
import xdmf  # noqa: E402
from run_frames import open_frames  # noqa: E402

PVBATCH = shutil.which("pvbatch")
needs_paraview = pytest.mark.skipif(PVBATCH is None, reason="pvbatch not installed (paraview, python3-paraview: ./install.sh --tests)")

# ParaView offers three readers for .xdmf (it asks which; Xdmf3ReaderS is preselected) and
# only the XDMF 2 reader for .xdmf2
READERS = [("run.xdmf", "Xdmf3ReaderS"), ("run.xdmf", "Xdmf3ReaderT"), ("run.xdmf2", "XDMFReader")]


@pytest.fixture(scope="module")
def run_file(tmp_path_factory):
    d = tmp_path_factory.mktemp("xdmf")
    cfg = synthetic.base_config(r_in=0.05, r_out=0.1, omega_in=1.0)
    times = 0.05 * np.arange(17)
    synthetic.sheared_run(d / "run.h5", cfg, times, contacts=True)
    return d / "run.h5"


def test_sidecars_point_into_the_run_file(run_file):
    outs, layout = xdmf.write_xdmf(run_file)
    assert [p.name for p in outs] == ["run.xdmf", "run.xdmf2"]
    n, t = layout["n_disks"], len(layout["times"])
    for p in outs:
        text = p.read_text()
        assert text.count('<Grid Name="snapshot') == t
        assert "run.h5:/particles/disks/position/value" in text
        # no data copied: besides the times and (xdmf3) one index list 0..N-1, a grid is a
        # few references whose length does not grow with N (the data would be > 40 N bytes)
        assert len(text) < 2000 * t + 8 * n + 2000 < 40 * n * t


@needs_paraview
@pytest.mark.parametrize("name,reader", READERS)
def test_paraview_reads_every_snapshot(run_file, tmp_path, name, reader):
    xdmf.write_xdmf(run_file)
    with open_frames(run_file) as fr:
        n, t = len(fr.run.radius), len(fr)
        steps = [0, t // 2, t - 1]
        expect = {k: fr.frame(k) for k in steps}
        species = fr.run.species
    out = tmp_path / "seen.npz"
    res = subprocess.run([PVBATCH, str(ROOT / "tests" / "pv_read_xdmf.py"), str(run_file.parent / name), reader,
                          str(out), *map(str, steps)], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0 and out.exists(), res.stdout[-2000:] + res.stderr[-3000:]
    assert "Skipping unrecognized array type" not in res.stderr, res.stderr[-2000:]
    seen = np.load(out)
    with h5py.File(run_file, "r") as f:        # the times as stored, not through a reader
        stored = f["particles/disks/position/time"][()]
    assert stored.size == t
    np.testing.assert_array_equal(seen["times"], stored)
    for k in steps:
        f = expect[k]
        assert seen[f"points_{k}"].shape == (n, 3)
        assert int(seen[f"cells_{k}"]) == n          # one vertex per disk
        np.testing.assert_array_equal(seen[f"points_{k}"][:, :2], f.position)
        np.testing.assert_array_equal(seen[f"points_{k}"][:, 2], 0.0)
        np.testing.assert_array_equal(seen[f"velocity_{k}"][:, :2], f.velocity)
        np.testing.assert_array_equal(seen[f"angular_velocity_{k}"], f.omega)
        np.testing.assert_array_equal(seen[f"radius_{k}"], f.radius)
        np.testing.assert_array_equal(seen[f"species_{k}"], species)
