"""`shearcell export`: a snapshot of a run.h5 as a LAMMPS data file and dump, round-tripped
through Debian's LAMMPS (read_data, run 0): the same positions, radii, masses and velocities,
and, with the model LAMMPS's granular pair style has (normal law "clamp", no bottom
friction), the same forces as the kernel's on that state."""
import json
import shutil
import subprocess
import sys

import h5py
import numpy as np
import pytest
from conftest import ROOT

KERNEL = ROOT / "build" / "bin" / "shearcell"
sys.path.insert(0, str(ROOT / "bench"))
import lammps_race  # noqa: E402

pytestmark = [pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built (./install.sh)"),
              pytest.mark.skipif(shutil.which("lmp") is None, reason="LAMMPS not installed (./install.sh --tests)")]


@pytest.fixture(scope="module")
def run_h5(tmp_path_factory):
    """A small couette cell (~300 disks at the paper's phi), sheared by the inner ring, 3 snapshots."""
    d = tmp_path_factory.mktemp("export")
    cfg = {"fill": {"phi": 0.811},
           "walls": {"inner": {"radius": 0.05, "omega": 0.5}, "outer": {"radius": 0.09}},
           "bottom_friction": {"mu": 2e-5},
           "protocol": {"compression_rate": 0.02, "relax_time": 0.2, "shear_time": 0.5},
           "output": {"snapshots": {"start": 0.2, "interval": 0.1, "count": 3}, "contacts": True,
                      "progress_interval": 1e6}}
    (d / "cell.json").write_text(json.dumps(cfg))
    subprocess.run([str(KERNEL), "run", "cell.json", "-o", "run.h5", "--quiet"], cwd=d, check=True, timeout=300)
    return d / "run.h5"


def lmp(cwd, script):
    (cwd / "in.lmp").write_text(script)
    r = subprocess.run(["lmp", "-in", "in.lmp", "-log", "none", "-screen", "none"], cwd=cwd, capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr


def read_dump(path):
    """Frames of a LAMMPS text dump: list of (timestep, column names, rows sorted by id)."""
    frames, lines, k = [], open(path).read().splitlines(), 0
    while k < len(lines):
        assert lines[k] == "ITEM: TIMESTEP"
        step = int(lines[k + 1])
        k += 2
        if lines[k] == "ITEM: TIME":
            k += 2
        n = int(lines[k + 1])
        cols = lines[k + 6].split()[2:]
        rows = np.array([[float(v) for v in l.split()] for l in lines[k + 7:k + 7 + n]])
        frames.append((step, cols, rows[np.argsort(rows[:, 0])]))
        k += 7 + n
    return frames


def test_lammps_reads_back_the_same_disks(run_h5, tmp_path):
    subprocess.run([str(KERNEL), "export", str(run_h5), "--frame", "1", "--lammps", "state.data"], cwd=tmp_path,
                   check=True)
    lmp(tmp_path, "units si\ndimension 2\natom_style sphere\nboundary f f p\ncomm_modify vel yes\n"
                  "read_data state.data\npair_style granular\n"
                  "pair_coeff * * hooke 352.1 0.19 tangential linear_nohistory 0.78947 0.44 damping velocity\n"
                  "neighbor 0.000742 bin\nfix flat all enforce2d\nrun 0\n"
                  "write_dump all custom back.dump id type x y radius mass vx vy omegaz "
                  "modify format float %.17g sort id\n")
    (_, cols, rows), = read_dump(tmp_path / "back.dump")
    c = {name: rows[:, k] for k, name in enumerate(cols)}
    with h5py.File(run_h5) as f:
        pos = f["particles/disks/position/value"][1]
        vel = f["particles/disks/velocity/value"][1]
        spin = f["particles/disks/angular_velocity/value"][1]
        radius, mass, species = f["particles/disks/radius"][()], f["particles/disks/mass"][()], f["particles/disks/species"][()]
        walls = {k: dict(f[f"walls/{k}"].attrs) for k in ("inner", "outer")}
    n = len(radius)
    disks = c["id"] <= n
    assert disks.sum() == n
    np.testing.assert_array_equal(c["id"][disks], np.arange(1, n + 1))
    np.testing.assert_array_equal(c["type"][disks], species + 1)
    np.testing.assert_array_equal(c["x"][disks], pos[:, 0])  # %.17g: the same doubles
    np.testing.assert_array_equal(c["y"][disks], pos[:, 1])
    np.testing.assert_array_equal(c["radius"][disks], radius)
    np.testing.assert_allclose(c["mass"][disks], mass, rtol=1e-14)
    np.testing.assert_array_equal(c["vx"][disks], vel[:, 0])
    np.testing.assert_array_equal(c["vy"][disks], vel[:, 1])
    np.testing.assert_array_equal(c["omegaz"][disks], spin)
    # The bumps: types 3 (inner) and 4 (outer), on their rings, as many as the file says.
    for t, ring in ((3, walls["inner"]), (4, walls["outer"])):
        b = c["type"] == t
        assert b.sum() == ring["bump_count"]
        np.testing.assert_allclose(np.hypot(c["x"][b], c["y"][b]), ring["radius"] + ring["bump_offset"], rtol=1e-14)
        np.testing.assert_array_equal(c["radius"][b], ring["bump_radius"])
        np.testing.assert_allclose(c["omegaz"][b], ring["omega"])


def test_lammps_gives_the_kernels_forces_on_the_exported_state(run_h5, tmp_path):
    cfg = lammps_race.read_config(run_h5)
    cfg["contact"]["normal_law"] = "clamp"
    cfg["bottom_friction"]["mu"] = 0.0
    ok, res = lammps_race.check_forces(tmp_path, run_h5, -1, cfg)
    walls = res["walls"]  # LAMMPS with the rings' smooth cylinders as granular walls: the whole model
    assert walls["contacts"] > 200  # a packing, not a gas
    assert walls["max_dforce_rel"] < 1e-9
    # LAMMPS's torque arm is a - delta/2 (the kernel's a): they differ as they come, and
    # agree once the script corrects for the arm.
    assert walls["max_dtorque_rel_raw"] > 1e-6
    assert walls["max_dtorque_rel_with_arm"] < 1e-9
    assert ok


def test_the_kernels_forces_change_with_the_model(run_h5, tmp_path):
    """--set reaches the force evaluation: bottom friction on moves the forces by about mu G."""
    def forces(*sets):
        out = tmp_path / "f.txt"
        subprocess.run([str(KERNEL), "export", str(run_h5), "--forces", str(out), *sum((["--set", s] for s in sets), [])],
                       check=True, cwd=tmp_path)
        return np.loadtxt(out)
    a = forces("bottom_friction.mu=0")
    b = forces("bottom_friction.mu=0.01")
    d = np.hypot(b[:, 1] - a[:, 1], b[:, 2] - a[:, 2])
    moving = d > 0
    assert moving.sum() > 100
    assert d.max() <= 0.01 * 0.005 * (1 + 1e-6)  # mu G of the heavier species


def test_dump_of_every_frame(run_h5, tmp_path):
    subprocess.run([str(KERNEL), "export", str(run_h5), "--frame", "all", "--dump", "all.dump"], cwd=tmp_path, check=True)
    frames = read_dump(tmp_path / "all.dump")
    with h5py.File(run_h5) as f:
        steps = f["particles/disks/position/step"][()]
        pos = f["particles/disks/position/value"][()]
    assert [s for s, _, _ in frames] == list(steps)
    for k, (_, cols, rows) in enumerate(frames):
        n = pos.shape[1]
        np.testing.assert_array_equal(rows[:n, cols.index("x")], pos[k, :, 0])
        np.testing.assert_array_equal(rows[:n, cols.index("y")], pos[k, :, 1])


def test_export_errors_name_the_problem(run_h5, tmp_path):
    r = subprocess.run([str(KERNEL), "export", str(run_h5), "--frame", "3", "--lammps", "x.data"], cwd=tmp_path,
                       capture_output=True, text=True)
    assert r.returncode == 2 and "no frame 3" in r.stderr
    r = subprocess.run([str(KERNEL), "export", str(tmp_path / "missing.h5"), "--lammps", "x.data"], cwd=tmp_path,
                       capture_output=True, text=True)
    assert r.returncode == 2 and "missing.h5" in r.stderr
    r = subprocess.run([str(KERNEL), "export", str(run_h5)], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 2 and "nothing to write" in r.stderr
