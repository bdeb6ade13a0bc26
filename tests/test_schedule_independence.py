"""The plan serves short study points from the long reference run; that is only right if a
run's trajectory does not depend on its length or its output schedule. Checked on the kernel."""
import json
import subprocess

import h5py
import numpy as np
import pytest
from conftest import ROOT

KERNEL = ROOT / "build" / "bin" / "shearcell"


def run(tmp_path, name, revolutions, interval, count, contacts):
    cfg = {"walls": {"inner": {"radius": 0.05, "omega": 1.0}, "outer": {"radius": 0.1}},
           "fill": {"phi": 0.811, "phi_definition": "paper"},
           "protocol": {"compression_rate": 0.05, "relax_time": 0.2, "shear_revolutions": revolutions},
           "output": {"snapshots": {"start": 0.5, "interval": interval, "count": count}, "contacts": contacts}}
    path = tmp_path / f"{name}.json"
    path.write_text(json.dumps(cfg))
    out = tmp_path / f"{name}.h5"
    subprocess.run([str(KERNEL), "run", str(path), "-o", str(out)], check=True, capture_output=True, timeout=300)
    with h5py.File(out) as f:
        return f["particles/disks/position/time"][()], f["particles/disks/position/value"][()]


@pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built (./install.sh)")
def test_longer_run_with_more_output_has_the_same_trajectory(tmp_path):
    ta, pa = run(tmp_path, "short", 0.3, 0.4, 4, False)
    tb, pb = run(tmp_path, "long", 0.6, 0.2, 15, True)
    for k, t in enumerate(ta):
        j = int(np.argmin(np.abs(tb - t)))
        assert tb[j] == t
        assert np.array_equal(pa[k], pb[j]), f"trajectories differ at t = {t}"
